// `tvm inspect` as a user runs it: the report's plumbing (grid taken from tracking.json,
// JSON / CSV shapes, ground truth found in a generated sample) — the measures themselves are
// checked against closed forms in tests/pipeline/quality_*.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/rod_sequence.h"
#include "pipeline/track/tracking_settings.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

using test::runCommand;
using ::testing::HasSubstr;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    out.push_back(line);
  return out;
}

TEST(CliInspect, ReadsTheGridFromTrackingJsonAndReportsEveryScope) {
  TVM_REQUIRE_SHARED(prism, "prism");
  test::ScratchDir dir;
  const auto out = dir / "tracked";
  const auto track =
      runCommand({TVM_CLI, "track", prism.string(), "--centers", "40", "--grid", "24",
                  "--lloyd-iterations", "10", "--out", out.string(), "--quiet"});
  ASSERT_EQ(track.exitCode, 0) << track.err;

  const auto json = runCommand({TVM_CLI, "inspect", out.string(), "--json"});
  ASSERT_EQ(json.exitCode, 0) << json.err;
  const auto report = nlohmann::json::parse(json.out);
  EXPECT_EQ(report["grid"], 24);
  EXPECT_EQ(report["grid_from"], "tracking.json");
  EXPECT_EQ(report["per_frame"].size(), 50u);
  EXPECT_EQ(report["per_center"].size(), 40u);
  for (const char* key : {"dfu", "centers_outside", "pca_compactness", "irregularity",
                          "volume_drift", "kabsch_rmsd", "voxel_size"})
    EXPECT_TRUE(report.contains(key)) << key;
  EXPECT_FALSE(report.contains("ground_truth"));  // the prism has none
  EXPECT_EQ(report["per_frame"][0]["kabsch_rmsd"], 0.0);
  // The prism turns rigidly: neighbourhoods move rigidly to well under a voxel.
  EXPECT_LT(report["kabsch_rmsd"]["rms"].get<double>(), report["voxel_size"].get<double>());

  // --grid wins over tracking.json.
  const auto other = runCommand({TVM_CLI, "inspect", out.string(), "--grid", "40", "--json"});
  ASSERT_EQ(other.exitCode, 0) << other.err;
  const auto otherReport = nlohmann::json::parse(other.out);
  EXPECT_EQ(otherReport["grid"], 40);
  EXPECT_EQ(otherReport["grid_from"], "option");
  EXPECT_LT(otherReport["voxel_size"].get<double>(), report["voxel_size"].get<double>());

  const auto csv = runCommand({TVM_CLI, "inspect", out.string(), "--csv"});
  ASSERT_EQ(csv.exitCode, 0) << csv.err;
  const auto rows = lines(csv.out);
  ASSERT_EQ(rows.size(), 1u + 1u + 50u + 40u);  // header, overall, frames, centers
  EXPECT_THAT(rows[0], HasSubstr("scope,index,dfu"));
  EXPECT_THAT(rows[1], HasSubstr("overall,"));
  EXPECT_THAT(rows[2], HasSubstr("frame,0,"));
  EXPECT_THAT(rows.back(), HasSubstr("center,39,"));
  const auto columns = [](const std::string& r) { return std::count(r.begin(), r.end(), ','); };
  for (const std::string& r : rows)
    EXPECT_EQ(columns(r), columns(rows[0])) << r;

  const auto text = runCommand({TVM_CLI, "inspect", out.string(), "--quiet"});
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_THAT(text.out, HasSubstr("24 (tracking.json)"));
  EXPECT_THAT(text.out, HasSubstr("PCA compactness"));
  EXPECT_THAT(text.out, HasSubstr("most irregular centers"));

  const auto both = runCommand({TVM_CLI, "inspect", out.string(), "--json", "--csv"});
  EXPECT_EQ(both.exitCode, 1);
  EXPECT_THAT(both.err, HasSubstr("one of --json and --csv"));
}

// Without tracking.json the cells are those `tvm track` would have made: its default grid.
TEST(CliInspect, WithoutTrackingJsonTheGridIsTheTrackersDefault) {
  test::ScratchDir dir;
  const auto rod = dir / "rod";
  test::writeRodSequence(rod, 2, true);
  ASSERT_EQ(TrackingSettings{}.voxelizer.resolution, 512);
  const auto json = runCommand({TVM_CLI, "inspect", rod.string(), "--json"});
  ASSERT_EQ(json.exitCode, 0) << json.err;
  const auto report = nlohmann::json::parse(json.out);
  EXPECT_EQ(report["grid"], 512);
  EXPECT_EQ(report["grid_from"], "default");
  EXPECT_FALSE(report.contains("convergence"));  // no record of the tracker's iterations
  const auto text = runCommand({TVM_CLI, "inspect", rod.string(), "--quiet"});
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_THAT(text.out, HasSubstr("512 (default)"));
  const auto help = runCommand({TVM_CLI, "inspect", "--help"});
  EXPECT_THAT(help.out, HasSubstr("else tvm track's default, 512"));
}

TEST(CliInspect, RefinedTrackingIsRecordedAndInspected) {
  TVM_REQUIRE_SHARED(prism, "prism");
  test::ScratchDir dir;
  const auto out = dir / "refined";
  const auto track =
      runCommand({TVM_CLI, "track", prism.string(), "--centers", "40", "--grid", "24",
                  "--lloyd-iterations", "10", "--refine", "--out", out.string(), "--quiet"});
  ASSERT_EQ(track.exitCode, 0) << track.err;
  std::ifstream file(out / "tracking.json");
  const auto json = nlohmann::json::parse(file);
  ASSERT_TRUE(json["settings"]["refinement"].is_object());
  ASSERT_TRUE(json.contains("refinement_result"));
  const auto& r = json["refinement_result"];
  const size_t kept = r["centers_kept"].get<size_t>();
  EXPECT_EQ(kept + r["dropped"].size(), 40u);
  EXPECT_LE(r["energy_after"].get<double>(), r["energy_before"].get<double>());

  const auto inspect = runCommand({TVM_CLI, "inspect", out.string(), "--json"});
  ASSERT_EQ(inspect.exitCode, 0) << inspect.err;
  const auto report = nlohmann::json::parse(inspect.out);
  EXPECT_EQ(report["centers_per_frame"].get<size_t>(), kept);
  EXPECT_EQ(report["centers_outside"]["total"], 0);
}

TEST(CliInspect, GeneratedSampleIsMeasuredAgainstItsGroundTruth) {
  test::ScratchDir dir;
  const auto sample = dir / "wave";
  const auto synth = runCommand({TVM_CLI, "synth", sample.string(), "--clip", "wave", "--frames",
                                 "6", "--vertices", "2500", "--centers", "80"});
  ASSERT_EQ(synth.exitCode, 0) << synth.err;
  // The generator's centers are the ground truth's own: no drift from it.
  const auto json = runCommand({TVM_CLI, "inspect", sample.string(), "--grid", "32", "--json"});
  ASSERT_EQ(json.exitCode, 0) << json.err;
  const auto report = nlohmann::json::parse(json.out);
  ASSERT_TRUE(report.contains("ground_truth")) << json.out.substr(0, 400);
  const double spacing = report["mean_center_spacing"].get<double>();
  EXPECT_LT(std::sqrt(report["ground_truth"]["mse_max"].get<double>()), 1e-4 * spacing);
  EXPECT_TRUE(report["per_frame"][3].contains("ground_truth_mse"));

  const auto missing = runCommand(
      {TVM_CLI, "inspect", sample.string(), "--ground-truth", (dir / "nowhere").string()});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_THAT(missing.err, HasSubstr("nowhere"));
}

}  // namespace
}  // namespace tvm
