#pragma once
// The edit log: every committed stroke with all its parameters, plus the session settings
// that shape the result, as plain JSON (`edits.json` beside a saved sequence). Numbers are
// written so they read back to the same float bits, so a replay is bit-identical.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/edit/edit_session.h"

namespace tvm {

struct EditLog {
  SessionSettings settings;
  std::vector<Stroke> strokes;
};

nlohmann::json toJson(const Stroke& stroke);
Stroke strokeFromJson(const nlohmann::json& json);  // throws Error
nlohmann::json toJson(const SessionSettings& settings);
SessionSettings settingsFromJson(const nlohmann::json& json);  // throws Error

nlohmann::json toJson(const EditLog& log);
EditLog editLogFromJson(const nlohmann::json& json);  // throws Error

void writeEditLog(const std::filesystem::path& file, const SessionSettings& settings,
                  const std::vector<Stroke>& strokes);
// Throws Error naming the file and what was wrong.
EditLog readEditLog(const std::filesystem::path& file);
// The same from the file's text (`fileName` for messages).
EditLog parseEditLog(std::string_view text, const std::string& fileName);

// Commits every stroke of `log` to `session` in order (progress over the whole log).
void replay(EditSession& session, const EditLog& log, const Progress& progress = {});

}  // namespace tvm
