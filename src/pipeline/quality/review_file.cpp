#include "pipeline/quality/review_file.h"

#include <array>
#include <chrono>
#include <ctime>
#include <limits>
#include <nlohmann/json.hpp>

#include "pipeline/formats/atomic_file.h"
#include "pipeline/formats/file_bytes.h"
#include "pipeline/formats/json_integer.h"

namespace tvm {

namespace {

constexpr std::array<EnumName<NoteSeverity>, 4> kSeverities = {{
    {NoteSeverity::Info, "info"},
    {NoteSeverity::Minor, "minor"},
    {NoteSeverity::Major, "major"},
    {NoteSeverity::Critical, "critical"},
}};
constexpr std::array<EnumName<ReviewVerdict>, 3> kVerdicts = {{
    {ReviewVerdict::Approved, "approved"},
    {ReviewVerdict::NeedsRetracking, "needs-retracking"},
    {ReviewVerdict::Rejected, "rejected"},
}};
constexpr std::array<EnumName<ReviewVerdict>, 1> kVerdictAliases = {{
    {ReviewVerdict::NeedsRetracking, "needs retracking"},
}};
constexpr int kMaxIndex = std::numeric_limits<int>::max();

nlohmann::json noteJson(const ReviewNote& n) {
  nlohmann::json j = nlohmann::json::object();
  if (n.firstFrame) j["frames"] = {*n.firstFrame, *n.lastFrame};
  if (!n.centers.empty()) j["centers"] = n.centers;
  j["comment"] = n.comment;
  j["severity"] = noteSeverityNames().name(n.severity);
  if (!n.author.empty()) j["author"] = n.author;
  if (!n.created.empty()) j["created"] = n.created;
  return j;
}

std::string text(const nlohmann::json& j, const char* key) {
  if (!j.contains(key)) return {};
  if (!j[key].is_string()) throw Error(std::string("'") + key + "' is not a string");
  return j[key].get<std::string>();
}

ReviewNote noteFrom(const nlohmann::json& j) {
  if (!j.is_object()) throw Error("is not an object");
  ReviewNote n;
  if (j.contains("frames") && !j["frames"].is_null()) {
    const auto& f = j["frames"];
    if (!f.is_array() || f.size() != 2) throw Error("'frames' is not [first, last]");
    n.firstFrame = jsonInteger<int>(f[0], "first frame", 0, kMaxIndex);
    n.lastFrame = jsonInteger<int>(f[1], "last frame", *n.firstFrame, kMaxIndex);
  }
  if (j.contains("centers")) {
    if (!j["centers"].is_array()) throw Error("'centers' is not a list");
    for (const auto& c : j["centers"])
      n.centers.push_back(jsonInteger<int>(c, "center", 0, kMaxIndex));
  }
  n.comment = text(j, "comment");
  n.severity = noteSeverityNames().parse(j.contains("severity") ? text(j, "severity") : "info");
  n.author = text(j, "author");
  n.created = text(j, "created");
  return n;
}

}  // namespace

const EnumNames<NoteSeverity>& noteSeverityNames() {
  static const EnumNames<NoteSeverity> names{"note severity", kSeverities, {}};
  return names;
}

const EnumNames<ReviewVerdict>& reviewVerdictNames() {
  static const EnumNames<ReviewVerdict> names{"verdict", kVerdicts, kVerdictAliases};
  return names;
}

std::string toJsonText(const Review& review) {
  nlohmann::json j = {{"format", "tvm-review"}, {"version", 1}};
  j["notes"] = nlohmann::json::array();
  for (const ReviewNote& n : review.notes)
    j["notes"].push_back(noteJson(n));
  if (review.verdict)
    j["verdict"] = {{"value", reviewVerdictNames().name(review.verdict->value)},
                    {"by", review.verdict->by},
                    {"at", review.verdict->at},
                    {"comment", review.verdict->comment}};
  return j.dump(2) + "\n";
}

Review reviewFromJsonText(std::string_view bytes, const std::string& what) {
  const nlohmann::json j = nlohmann::json::parse(bytes, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw Error(what + ": not a JSON object");
  // value() would throw nlohmann's own exception for a format that is not a string.
  if (!j.contains("format") || j["format"] != "tvm-review")
    throw Error(what + ": expected \"format\": \"tvm-review\"");
  Review review;
  try {
    const int version = jsonInteger<int>(j.at("version"), "version", 1, kMaxIndex);
    if (version != 1) throw Error("version " + std::to_string(version) + " (expected 1)");
    if (j.contains("notes")) {
      if (!j["notes"].is_array()) throw Error("'notes' is not a list");
      for (size_t i = 0; i < j["notes"].size(); ++i)
        try {
          review.notes.push_back(noteFrom(j["notes"][i]));
        } catch (const std::exception& e) {
          throw Error("note " + std::to_string(i) + ": " + e.what());
        }
    }
    if (j.contains("verdict") && !j["verdict"].is_null()) {
      const auto& v = j["verdict"];
      if (!v.is_object() || !v.contains("value") || !v["value"].is_string())
        throw Error("'verdict' needs a \"value\": " + reviewVerdictNames().expected());
      review.verdict = Verdict{reviewVerdictNames().parse(v["value"].get<std::string>()),
                               text(v, "by"), text(v, "at"), text(v, "comment")};
    }
  } catch (const std::exception& e) {
    throw Error(what + ": " + e.what());
  }
  return review;
}

void writeReviewFile(const std::filesystem::path& file, const Review& review) {
  writeFileAtomically(file, toJsonText(review));
}

Review readReviewFile(const std::filesystem::path& file) {
  return reviewFromJsonText(readFileBytes(file), file.string());
}

std::string utcTimestamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char out[32];
  std::strftime(out, sizeof out, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return out;
}

}  // namespace tvm
