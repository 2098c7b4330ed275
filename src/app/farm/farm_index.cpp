#include "app/farm/farm_index.h"

#include <cstdio>
#include <fstream>

#include "pipeline/formats/atomic_file.h"

namespace tvm::farm {
namespace fs = std::filesystem;
namespace {

// The verdict-ready figures of `tvm inspect --json`'s output.
nlohmann::json metricsOf(const nlohmann::json& qa) {
  nlohmann::json m = {{"frames", qa.value("frames", 0)},
                      {"centers", qa.value("centers_per_frame", 0)},
                      {"dfu_mean", qa.at("dfu").value("mean", 0.0)},
                      {"dfu_max", qa.at("dfu").value("max", 0.0)},
                      {"centers_outside_total", qa.at("centers_outside").value("total", 0)},
                      {"kabsch_rmsd", qa.at("kabsch_rmsd").value("rms", 0.0)},
                      {"pca_compactness_percent", qa.at("pca_compactness").value("percent", 0.0)},
                      {"irregularity", qa.value("irregularity", 0.0)},
                      {"cell_volume_drift", qa.at("cell_volume_drift").value("rms", 0.0)}};
  if (qa.contains("convergence") && qa["convergence"].contains("capped_ranges"))
    m["frames_at_iteration_cap"] = qa["convergence"]["capped_ranges"];
  if (qa.contains("ground_truth"))
    m["ground_truth_mse"] = qa["ground_truth"].value("mse_mean", 0.0);
  return m;
}

}  // namespace

nlohmann::json farmIndex(const Farm& farm, const std::vector<SequenceStatus>& status) {
  nlohmann::json sequences = nlohmann::json::array(), failures = nlohmann::json::array();
  for (size_t i = 0; i < status.size(); ++i) {
    const FarmSequence& s = farm.sequences[i];
    nlohmann::json entry = toJson(status[i]);
    entry["input"] = s.input;
    entry["output"] = s.output;
    const fs::path qaFile = farm.folder / "qa" / (s.name + ".json");
    std::ifstream in(qaFile);
    const nlohmann::json qa = in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
    if (qa.is_object() && qa.contains("dfu")) {
      try {
        entry["metrics"] = metricsOf(qa);
        entry["report"] = (farm.folder / "qa" / (s.name + ".html")).string();
      } catch (const nlohmann::json::exception&) {
        entry["metrics"] = nullptr;  // a QA file of another shape: the report still says it
      }
    }
    if (status[i].state == SequenceState::Failed)
      failures.push_back({{"name", s.name}, {"reason", status[i].detail}});
    sequences.push_back(entry);
  }
  return {{"farm", farm.folder},
          {"sequences", sequences},
          {"failures", failures},
          {"done", sequences.size() - failures.size()}};
}

std::string indexTable(const nlohmann::json& index) {
  std::string text = "sequence\tstate\tDFU\toutside\tKabsch RMSD\tdetail\n";
  for (const auto& s : index.at("sequences")) {
    char figures[128] = "-\t-\t-";
    if (s.contains("metrics") && s["metrics"].is_object())
      std::snprintf(figures, sizeof figures, "%.4f\t%d\t%.4g",
                    s["metrics"]["dfu_mean"].get<double>(),
                    s["metrics"]["centers_outside_total"].get<int>(),
                    s["metrics"]["kabsch_rmsd"].get<double>());
    text += s.at("name").get<std::string>() + "\t" + s.at("state").get<std::string>() + "\t" +
            figures + "\t" + s.at("detail").get<std::string>() + "\n";
  }
  if (!index.at("failures").empty()) {
    text += "\nfailures:\n";
    for (const auto& f : index["failures"])
      text +=
          "  " + f.at("name").get<std::string>() + ": " + f.at("reason").get<std::string>() + "\n";
  }
  return text;
}

void writeFarmIndex(const Farm& farm, const nlohmann::json& index) {
  writeFileAtomically(farm.folder / "index.json", index.dump(2) + "\n");
  writeFileAtomically(farm.folder / "index.txt", indexTable(index));
}

}  // namespace tvm::farm
