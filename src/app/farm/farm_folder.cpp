#include "app/farm/farm_folder.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "pipeline/formats/atomic_file.h"
#include "pipeline/model/error.h"

namespace tvm::farm {
namespace fs = std::filesystem;

std::vector<FarmSequence> farmSequences(const std::vector<fs::path>& inputs, const fs::path& farm) {
  std::vector<FarmSequence> out;
  std::set<std::string> taken;
  for (const fs::path& input : inputs) {
    const fs::path absolute = fs::absolute(input).lexically_normal();
    const fs::path clean = absolute.has_filename() ? absolute : absolute.parent_path();
    std::string name = clean.filename().string();
    for (int n = 2; taken.count(name); ++n)
      name = clean.filename().string() + "-" + std::to_string(n);
    taken.insert(name);
    out.push_back({name, clean, fs::absolute(farm).lexically_normal() / "tracked" / name});
  }
  return out;
}

std::vector<fs::path> readSequenceList(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot read (expected a list of sequence folders)");
  std::vector<fs::path> out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' '))
      line.pop_back();
    if (line.empty() || line.front() == '#') continue;
    fs::path folder = line;
    if (folder.is_relative()) folder = file.parent_path() / folder;
    if (!fs::is_directory(folder))
      throw Error(file.string() + ":" + std::to_string(number) + ": '" + line +
                  "' is not a folder (expected one sequence folder per line)");
    out.push_back(folder);
  }
  if (out.empty()) throw Error(file.string() + ": lists no sequence folders");
  return out;
}

void writeFarm(const Farm& farm) {
  nlohmann::json sequences = nlohmann::json::array();
  for (const FarmSequence& s : farm.sequences)
    sequences.push_back({{"name", s.name}, {"input", s.input}, {"output", s.output}});
  const nlohmann::json json = {{"engine", farm.engine},
                               {"partition", farm.partition},
                               {"time", farm.timeLimit},
                               {"tvm", farm.tvm},
                               {"track_options", farm.trackOptions},
                               {"segments", farm.segments},
                               {"overlap", farm.overlap},
                               {"cpus_per_task", farm.cpusPerTask},
                               {"sequences", sequences},
                               {"jobs",
                                {{"track", farm.jobs.track},
                                 {"segments", farm.jobs.segments},
                                 {"stitch", farm.jobs.stitch},
                                 {"qa", farm.jobs.qa},
                                 {"summary", farm.jobs.summary}}}};
  writeFileAtomically(farm.folder / "farm.json", json.dump(2) + "\n");
}

Farm readFarm(const fs::path& folder) {
  const fs::path file = folder / "farm.json";
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": not found (expected the folder of a tvm farm submit)");
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    Farm farm;
    farm.folder = fs::absolute(folder).lexically_normal();
    farm.engine = j.at("engine").get<std::string>();
    farm.partition = j.at("partition").get<std::string>();
    farm.timeLimit = j.at("time").get<std::string>();
    farm.tvm = j.at("tvm").get<std::string>();
    farm.trackOptions = j.at("track_options").get<std::vector<std::string>>();
    farm.segments = j.at("segments").get<size_t>();
    farm.overlap = j.at("overlap").get<size_t>();
    farm.cpusPerTask = j.value("cpus_per_task", 1);
    for (const auto& s : j.at("sequences"))
      farm.sequences.push_back({s.at("name").get<std::string>(), s.at("input").get<std::string>(),
                                s.at("output").get<std::string>()});
    const auto& jobs = j.at("jobs");
    farm.jobs = {jobs.at("track").get<std::string>(), jobs.at("segments").get<std::string>(),
                 jobs.at("stitch").get<std::string>(), jobs.at("qa").get<std::string>(),
                 jobs.at("summary").get<std::string>()};
    return farm;
  } catch (const nlohmann::json::exception& e) {
    throw Error(file.string() + ": malformed farm record (" + e.what() + ")");
  }
}

void writeTasksFile(const Farm& farm) {
  std::string text;
  for (const FarmSequence& s : farm.sequences) {
    for (const std::string& field : {s.input.string(), s.output.string(), s.name})
      if (field.find_first_of("\t\n\r") != std::string::npos)
        throw Error("farm: '" + field + "' holds a tab or a line break, which tasks.txt cannot");
    text += s.input.string() + "\t" + s.output.string() + "\t" + s.name + "\n";
  }
  writeFileAtomically(farm.folder / "tasks.txt", text);
}

fs::path taskLog(const Farm& farm, const std::string& kind, size_t task) {
  return farm.folder / "logs" / (kind + "_" + std::to_string(task) + ".log");
}

fs::path taskExitFile(const Farm& farm, const std::string& kind, size_t task) {
  return farm.folder / "state" / (kind + "_" + std::to_string(task) + ".exit");
}

}  // namespace tvm::farm
