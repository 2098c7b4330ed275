#include "app/farm/job_scripts.h"

#include <sys/stat.h>

#include <fstream>
#include <sstream>

#include "app/farm/farm_templates.h"
#include "pipeline/formats/atomic_file.h"
#include "pipeline/model/error.h"

namespace tvm::farm {
namespace fs = std::filesystem;

std::string templateText(const std::string& name, const fs::path& folder) {
  if (folder.empty()) {
    const std::string* text = builtInTemplate(name);
    if (!text) throw Error("farm: no built-in template '" + name + "'");
    return *text;
  }
  std::ifstream in(folder / name, std::ios::binary);
  if (!in) throw Error((folder / name).string() + ": cannot read (expected a job script template)");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string fillTemplate(const std::string& text, const std::map<std::string, std::string>& values,
                         const std::string& templateName) {
  std::string out;
  size_t at = 0;
  while (true) {
    const size_t open = text.find('@', at);
    if (open == std::string::npos) break;
    const size_t close = text.find('@', open + 1);
    const std::string key =
        close == std::string::npos ? "" : text.substr(open + 1, close - open - 1);
    const bool placeholder =
        !key.empty() && key.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ_") == std::string::npos;
    if (!placeholder) {  // a plain @ (e.g. --signal=B:TERM@120)
      out.append(text, at, open + 1 - at);
      at = open + 1;
      continue;
    }
    const auto value = values.find(key);
    if (value == values.end())
      throw Error(templateName + ": unknown placeholder @" + key +
                  "@ (known: TVM, FARM, FARM_DIR, " +
                  "ARRAY, CPUS, SEGMENTS, OVERLAP, TRACK_OPTIONS, SBATCH_OPTIONS)");
    out.append(text, at, open - at);
    out += value->second;
    at = close + 1;
  }
  out.append(text, at, std::string::npos);
  return out;
}

std::string shellQuoted(const std::string& word) {
  if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                              "0123456789_-./=:,+") == std::string::npos)
    return word;
  std::string out = "'";
  for (char c : word)
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

namespace {

std::string arrayOf(size_t tasks) {
  std::string range = "0";
  if (tasks > 1) range.append("-").append(std::to_string(tasks - 1));  // (GCC 12 -Wrestrict
  return range;                                                        // on "0-" + string)
}

std::string sbatchOptions(const Farm& farm) {
  std::string lines;
  if (!farm.partition.empty()) lines += "#SBATCH --partition=" + farm.partition + "\n";
  if (!farm.timeLimit.empty()) lines += "#SBATCH --time=" + farm.timeLimit + "\n";
  return lines;
}

}  // namespace

std::map<std::string, fs::path> writeJobScripts(const Farm& farm, const fs::path& templates) {
  std::string trackOptions;
  for (const std::string& option : farm.trackOptions)
    trackOptions += (trackOptions.empty() ? "" : " ") + shellQuoted(option);
  const size_t n = farm.sequences.size();
  const bool segmented = farm.segments > 1;
  std::map<std::string, std::string> values = {
      {"TVM", shellQuoted(farm.tvm.string())},
      {"FARM", shellQuoted(farm.folder.string())},
      // #SBATCH lines take no quotes: the folder as it is (tvm farm submit refuses blanks).
      {"FARM_DIR", farm.folder.string()},
      {"CPUS", std::to_string(farm.cpusPerTask)},
      {"SEGMENTS", std::to_string(farm.segments)},
      {"OVERLAP", std::to_string(farm.overlap)},
      {"TRACK_OPTIONS", trackOptions},
      {"SBATCH_OPTIONS", sbatchOptions(farm)}};
  const fs::path jobs = farm.folder / "jobs";
  fs::create_directories(jobs);
  std::map<std::string, fs::path> written;
  const auto write = [&](const std::string& job, size_t tasks) {
    const std::string name = job == "common" ? "common.sh" : job + ".sbatch";
    values["ARRAY"] = arrayOf(tasks);
    writeFileAtomically(jobs / name, fillTemplate(templateText(name, templates), values, name));
    ::chmod((jobs / name).c_str(), 0755);
    written[job] = jobs / name;
  };
  write("common", 1);
  if (segmented) {
    write("segment", n * farm.segments);
    write("stitch", n);
  } else {
    write("track", n);
  }
  write("qa", n);
  write("summary", 1);
  return written;
}

}  // namespace tvm::farm
