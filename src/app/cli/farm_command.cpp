// `tvm farm submit|status|collect`: tracking and QA of many sequences on a cluster under Slurm.
// submit writes a farm folder (farm_folder.h) with the job scripts made from their templates
// (job_scripts.h) and submits them with sbatch: a job array tracking one sequence per task
// (or one segment per task, then a stitch array), a QA array whose task k waits for tracking
// task k, and a summary job that runs after all of them however they ended. status says
// where each sequence is; collect writes the index of all of them.
#include <cctype>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/cli/commands.h"
#include "app/farm/child_process.h"
#include "app/farm/farm_folder.h"
#include "app/farm/farm_index.h"
#include "app/farm/farm_status.h"
#include "app/farm/job_scripts.h"
#include "app/farm/slurm.h"
#include "pipeline/model/error.h"

namespace tvm::cli {
namespace fs = std::filesystem;
using namespace tvm::farm;

namespace {

struct SubmitArguments {
  std::vector<std::string> sequences;
  std::string list, engine = "slurm", partition, time, out, trackOptions, templates, tvm;
  size_t segments = 1, overlap = 4;
  int cpus = 1;
  bool dryRun = false;
};

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;)
    out.push_back(w);
  return out;
}

Farm newFarm(const SubmitArguments& a) {
  if (a.engine != "slurm")
    throw Error("farm: --engine " + a.engine +
                " is not supported (expected slurm; for another "
                "scheduler adapt the templates, see --templates)");
  if (a.sequences.empty() == a.list.empty())
    throw Error("farm: give the sequence folders or --list FILE (one of the two)");
  std::vector<fs::path> inputs;
  if (!a.list.empty()) inputs = readSequenceList(a.list);
  for (const std::string& s : a.sequences) {
    if (!fs::is_directory(s)) throw Error("farm: " + s + ": not a folder (expected a sequence)");
    inputs.push_back(s);
  }
  Farm farm;
  farm.folder = fs::absolute(a.out).lexically_normal();
  for (char c : farm.folder.string())
    if (std::isspace(static_cast<unsigned char>(c)))
      throw Error("farm: --out " + a.out +
                  ": the farm folder's path may not hold blanks "
                  "(Slurm's #SBATCH --output lines take it as it is)");
  if (fs::exists(farm.folder) && !fs::is_empty(farm.folder))
    throw Error("farm: output folder '" + a.out + "' already exists and is not empty");
  farm.partition = a.partition;
  farm.timeLimit = a.time;
  farm.tvm = a.tvm.empty() ? selfExecutable() : fs::absolute(a.tvm);
  farm.trackOptions = words(a.trackOptions);
  farm.segments = a.segments;
  farm.overlap = a.overlap;
  farm.cpusPerTask = a.cpus;
  farm.sequences = farmSequences(inputs, farm.folder);
  return farm;
}

void submit(const SubmitArguments& a) {
  Farm farm = newFarm(a);
  for (const char* sub : {"logs", "qa", "state", "tracked", "jobs"})
    fs::create_directories(farm.folder / sub);
  writeTasksFile(farm);
  const auto scripts = writeJobScripts(farm, a.templates);
  writeFarm(farm);
  if (a.dryRun) {
    std::cout << farm.folder.string() << ": job scripts written to "
              << (farm.folder / "jobs").string() << " (not submitted)\n";
    return;
  }
  std::string tracking;
  if (farm.segments > 1) {
    farm.jobs.segments = submitJob(scripts.at("segment"));
    writeFarm(farm);
    farm.jobs.stitch = submitJob(scripts.at("stitch"), "afterany:" + farm.jobs.segments);
    tracking = farm.jobs.stitch;
  } else {
    farm.jobs.track = submitJob(scripts.at("track"));
    tracking = farm.jobs.track;
  }
  writeFarm(farm);
  farm.jobs.qa = submitJob(scripts.at("qa"), "aftercorr:" + tracking);
  writeFarm(farm);
  std::string all = farm.jobs.segments.empty() ? "" : ":" + farm.jobs.segments;
  farm.jobs.summary =
      submitJob(scripts.at("summary"), "afterany" + all + ":" + tracking + ":" + farm.jobs.qa);
  writeFarm(farm);
  std::cout << farm.folder.string() << ": " << farm.sequences.size() << " sequences submitted ("
            << (farm.segments > 1 ? "segments " + farm.jobs.segments + ", stitch " : "track ")
            << tracking << ", QA " << farm.jobs.qa << ", summary " << farm.jobs.summary << ")\n";
}

// The scheduler's view, or none when its commands cannot run here (the folders still say
// most of it).
SchedulerView viewOf(const Farm& farm, std::string& note) {
  try {
    return schedulerView(farm);
  } catch (const Error& e) {
    note = std::string("scheduler not reachable (") + e.what() + "); from the folders only";
    return {};
  }
}

void status(const std::string& folder, bool json) {
  const Farm farm = readFarm(folder);
  std::string note;
  const SchedulerView view = viewOf(farm, note);
  const std::vector<SequenceStatus> all = farmStatus(farm, view);
  if (json) {
    nlohmann::json out = nlohmann::json::array();
    for (const SequenceStatus& s : all)
      out.push_back(toJson(s));
    std::cout << nlohmann::json{{"farm", farm.folder}, {"sequences", out}}.dump(2) << "\n";
    return;
  }
  if (!note.empty()) std::cerr << "farm: " << note << "\n";
  for (const SequenceStatus& s : all)
    std::cout << s.name << ": " << toString(s.state) << " — " << s.detail << "\n";
  std::cout << (fs::exists(farm.folder / "index.json")
                    ? "summary: " + (farm.folder / "index.txt").string()
                    : std::string("summary: not yet written"))
            << "\n";
}

void collect(const std::string& folder, bool json) {
  const Farm farm = readFarm(folder);
  std::string note;
  const SchedulerView view = viewOf(farm, note);
  if (!note.empty()) std::cerr << "farm: " << note << "\n";
  const nlohmann::json index = farmIndex(farm, farmStatus(farm, view));
  writeFarmIndex(farm, index);
  std::cout << (json ? index.dump(2) + "\n" : indexTable(index));
}

void addSubmit(CLI::App& farm) {
  auto* c = farm.add_subcommand("submit", "Write a farm folder with job scripts and submit them");
  auto a = std::make_shared<SubmitArguments>();
  c->add_option("sequences", a->sequences, "Sequence folders");
  c->add_option("--list", a->list, "A file listing sequence folders, one per line");
  c->add_option("--out", a->out, "The farm folder (new): scripts, logs, tracked copies, QA")
      ->required();
  c->add_option("--engine", a->engine, "Scheduler: slurm")->capture_default_str();
  c->add_option("--partition", a->partition, "Slurm partition of every job");
  c->add_option("--time", a->time, "Time limit of each task (sbatch --time)");
  c->add_option("--segments", a->segments,
                "Track each sequence as this many segments, one array task (node) each, then "
                "stitch")
      ->capture_default_str();
  c->add_option("--overlap", a->overlap, "Frames each segment reaches into the next")
      ->capture_default_str();
  c->add_option("--cpus", a->cpus, "CPUs per task (sbatch --cpus-per-task)")->capture_default_str();
  c->add_option("--track-options", a->trackOptions,
                "Options for every tvm track, as one string (e.g. \"--centers 1000 --grid 256\")");
  c->add_option("--templates", a->templates,
                "Folder of job script templates to use instead of the built-in ones");
  c->add_option("--tvm", a->tvm, "The tvm program the jobs run (default: this one)");
  c->add_flag("--dry-run", a->dryRun, "Write the folder and scripts, submit nothing");
  c->callback([a] { submit(*a); });
}

}  // namespace

void addFarmCommand(CLI::App& app) {
  auto* farm = app.add_subcommand(
      "farm", "Track and QA many sequences on a cluster (Slurm): submit, status, collect");
  farm->require_subcommand(1);
  addSubmit(*farm);
  auto folder = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto* s = farm->add_subcommand("status", "Where every sequence of a farm folder is");
  s->add_option("folder", *folder, "The farm folder")->required();
  s->add_flag("--json", *json, "Machine-readable output");
  s->callback([folder, json] { status(*folder, *json); });
  auto* c = farm->add_subcommand(
      "collect", "Write the farm folder's index (index.json, index.txt) of every sequence");
  c->add_option("folder", *folder, "The farm folder")->required();
  c->add_flag("--json", *json, "Print the index as JSON");
  c->callback([folder, json] { collect(*folder, *json); });
}

}  // namespace tvm::cli
