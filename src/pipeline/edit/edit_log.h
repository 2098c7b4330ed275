#pragma once
// The edit log: every committed stroke with all its parameters, plus the session settings
// that shape the result, as plain JSON (`edits.json` beside a saved sequence). Numbers are
// written so they read back to the same float bits, so a replay is bit-identical. Brush,
// carry and binding are in their JSON form (stroke_settings_json.h).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/edit/operation.h"
#include "pipeline/edit/session_settings.h"

namespace tvm {

// Version 2 nests the falloff ({"shape", "radius"}) and the time window ({"shape",
// "halfWidth"}) and names the methods by what they do ("chained-kabsch", "linear-distance");
// version 1 logs (flat, "published") still read.
inline constexpr int kEditLogVersion = 2;

struct EditLog {
  SessionSettings settings;
  std::vector<Stroke> strokes;
  // The logs of the folders this one's input was saved from, oldest first (each made the
  // next one's input): kept so a saved copy tells its whole story.
  std::vector<EditLog> earlier;
};

nlohmann::json toJson(const Stroke& stroke);
Stroke strokeFromJson(const nlohmann::json& json);  // throws Error
nlohmann::json toJson(const SessionSettings& settings);
SessionSettings settingsFromJson(const nlohmann::json& json);  // throws Error

nlohmann::json toJson(const EditLog& log);
EditLog editLogFromJson(const nlohmann::json& json);  // throws Error

void writeEditLog(const std::filesystem::path& file, const EditLog& log);
// Throws Error naming the file and what was wrong.
EditLog readEditLog(const std::filesystem::path& file);
// The same from the file's text (`fileName` for messages).
EditLog parseEditLog(std::string_view text, const std::string& fileName);

}  // namespace tvm
