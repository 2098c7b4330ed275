// `tvm inspect --report out.html`, `--compare` and the per-center metrics in --json, as a user
// runs them; the report checked in a real headless Chromium (Debian's `chromium`, from
// packaging/install-deps.sh --tests): it renders, names every metric, and every figure it
// shows is the figure `tvm inspect --json` prints at the JSON pointer the figure carries.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "support/run_command.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

namespace fs = std::filesystem;
using test::runCommand;
using ::testing::HasSubstr;
using ::testing::Not;

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The chromium binary, or empty.
std::string chromium() {
  if (const char* given = std::getenv("TVM_CHROMIUM")) return given;
  for (const char* path : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (fs::exists(path)) return path;
  return {};
}

// A generated sample with ground truth, and a review of it.
fs::path sample(const test::ScratchDir& dir) {
  const fs::path s = dir / "wave";
  const auto synth = runCommand({TVM_CLI, "synth", s.string(), "--clip", "wave", "--frames", "8",
                                 "--vertices", "2500", "--centers", "80"});
  EXPECT_EQ(synth.exitCode, 0) << synth.err;
  std::ofstream(s / "review.json") << R"({"format": "tvm-review", "version": 1,
    "notes": [{"frames": [2, 4], "centers": [7, 9], "comment": "left hand <wobbles>",
               "severity": "major", "author": "ana"}],
    "verdict": {"value": "needs-retracking", "by": "ana", "at": "2025-01-31T14:20:00Z"}})";
  return s;
}

TEST(CliInspectReport, JsonHasEveryPerCenterMetricAndTheOlderKeys) {
  test::ScratchDir dir;
  const fs::path s = sample(dir);
  const auto run = runCommand({TVM_CLI, "inspect", s.string(), "--grid", "32", "--json"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  const auto& m = j["center_metrics"];
  std::vector<std::string> keys;
  for (const auto& metric : m["metrics"])
    keys.push_back(metric["key"]);
  EXPECT_EQ(keys, (std::vector<std::string>{"uniformity", "outside", "kabsch_rmsd", "irregularity",
                                            "smoothness", "pca_residual", "cell_volume_drift",
                                            "ground_truth_error"}));
  EXPECT_EQ(m["per_frame"].size(), 8u);
  EXPECT_NEAR(m["per_frame"][3]["dfu"].get<double>(), j["per_frame"][3]["dfu"].get<double>(), 1e-6);
  EXPECT_NEAR(m["pca_residual_percent"].get<double>(),
              j["pca_compactness"]["percent"].get<double>(), 1e-6);
  // The generator's centers are its ground truth's.
  EXPECT_LT(m["overall"]["ground_truth_error"]["max"].get<double>(),
            1e-4 * j["mean_center_spacing"].get<double>());
  EXPECT_EQ(j["cell_volume_drift"], j["volume_drift"]);  // renamed; the old key stays
  EXPECT_TRUE(j["legend"].contains("pca_compactness"));
  EXPECT_EQ(m["worst_centers"]["kabsch_rmsd"].size(), 10u);

  const auto text = runCommand({TVM_CLI, "inspect", s.string(), "--grid", "32", "--explain"});
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_THAT(text.out, HasSubstr("cell-volume drift"));
  EXPECT_THAT(text.out, HasSubstr("PCA compactness: % beyond 10 components"));
  EXPECT_THAT(text.out, HasSubstr("what the figures mean"));
  EXPECT_THAT(text.out, HasSubstr("trajectory jitter"));
}

TEST(CliInspectReport, MetricsCacheIsUsedForTheSameCentersOnly) {
  test::ScratchDir dir;
  const fs::path s = sample(dir);
  const fs::path cache = dir / "state" / "metrics.bin";
  fs::create_directories(cache.parent_path());
  const std::vector<std::string> args = {TVM_CLI,
                                         "inspect",
                                         s.string(),
                                         "--grid",
                                         "32",
                                         "--metrics-cache",
                                         cache.string(),
                                         "--voxel-cache",
                                         (dir / "state" / "voxels.bin").string(),
                                         "--json"};
  const auto first = runCommand(args);
  ASSERT_EQ(first.exitCode, 0) << first.err;
  EXPECT_TRUE(fs::exists(cache));
  auto quiet = args;
  quiet.back() = "--quiet";
  const auto second = runCommand(quiet);
  ASSERT_EQ(second.exitCode, 0) << second.err;
  EXPECT_THAT(second.out, HasSubstr("read from the cache"));
  const auto again = runCommand(args);
  EXPECT_EQ(nlohmann::json::parse(again.out)["center_metrics"],
            nlohmann::json::parse(first.out)["center_metrics"]);
  // Other options (here the PCA's components): measured again, and said why.
  auto other = quiet;
  other.insert(other.end(), {"--pca-components", "4"});
  const auto third = runCommand(other);
  EXPECT_THAT(third.out, Not(HasSubstr("read from the cache")));
  EXPECT_THAT(third.err, HasSubstr("other centers"));
}

// Every element carrying data-json: its full value is --json's at that pointer, and the text
// shown is that value (× the cell's display scale) to its printed digits.
void expectFiguresMatch(const std::string& dom, const nlohmann::json& json, size_t& checked) {
  const std::regex cell(
      R"re(data-json="([^"]+)" data-value="([^"]+)" data-scale="([^"]+)">([^<]*)<)re");
  for (std::sregex_iterator i(dom.begin(), dom.end(), cell), end; i != end; ++i) {
    const std::string pointer = (*i)[1];
    const double value = std::stod((*i)[2]), scale = std::stod((*i)[3]);
    const std::string shown = (*i)[4];
    ASSERT_TRUE(json.contains(nlohmann::json::json_pointer(pointer))) << pointer;
    const double expected = json.at(nlohmann::json::json_pointer(pointer)).get<double>();
    EXPECT_NEAR(value, expected, 1e-6 * std::max(1.0, std::abs(expected))) << pointer;
    EXPECT_NEAR(std::stod(shown), expected * scale, 1e-3 * std::abs(expected * scale) + 1e-12)
        << pointer << " shows " << shown;
    ++checked;
  }
}

TEST(CliInspectReport, ComparesTwoTrackingsOfTheSameMeshes) {
  TVM_REQUIRE_SHARED(prism, "prism");
  test::ScratchDir dir;
  const auto track = [&](const std::string& seed, const std::string& centers, const fs::path& out) {
    const auto r =
        runCommand({TVM_CLI, "track", prism.string(), "--centers", centers, "--grid", "24",
                    "--lloyd-iterations", "10", "--seed", seed, "--out", out.string(), "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
  };
  track("1", "40", dir / "a");
  track("2", "40", dir / "b");
  track("3", "30", dir / "c");
  const auto same = runCommand(
      {TVM_CLI, "inspect", (dir / "a").string(), "--compare", (dir / "b").string(), "--json"});
  ASSERT_EQ(same.exitCode, 0) << same.err;
  const auto j = nlohmann::json::parse(same.out);
  const auto& c = j["compare"];
  EXPECT_EQ(c["per_center"], true);
  EXPECT_EQ(c["per_frame"].size(), 50u);
  EXPECT_EQ(c["overall"]["dfu"]["mean"][0], j["center_metrics"]["overall"]["dfu"]["mean"]);
  EXPECT_EQ(c["centers"]["kabsch_rmsd"]["change"].size(), 40u);
  // The report's comparison shows --json's figures (read from the file: every cell carries
  // its pointer, the browser test below checks the rendered page).
  const fs::path html = dir / "compare.html";
  const auto report = runCommand({TVM_CLI, "inspect", (dir / "a").string(), "--compare",
                                  (dir / "b").string(), "--report", html.string(), "--quiet"});
  ASSERT_EQ(report.exitCode, 0) << report.err;
  const std::string page = readText(html);
  EXPECT_THAT(page, HasSubstr("Centers that changed most"));
  EXPECT_THAT(page, HasSubstr("data-json=\"/compare/centers/kabsch_rmsd/most_changed/0/a\""));
  EXPECT_THAT(page, HasSubstr("data-json=\"/compare/overall/dfu/mean/1\""));
  size_t checked = 0;
  expectFiguresMatch(page, j, checked);
  EXPECT_GT(checked, 100u);
  const auto other = runCommand(
      {TVM_CLI, "inspect", (dir / "a").string(), "--compare", (dir / "c").string(), "--quiet"});
  ASSERT_EQ(other.exitCode, 0) << other.err;
  EXPECT_THAT(other.out, HasSubstr("compared with"));
  EXPECT_THAT(other.out, HasSubstr("center counts differ"));
  const auto wrong = runCommand(
      {TVM_CLI, "inspect", (dir / "a").string(), "--compare", (dir / "nowhere").string()});
  EXPECT_EQ(wrong.exitCode, 1);
  // A report of a metric this folder has no data for, or of no metric at all.
  const auto noTruth =
      runCommand({TVM_CLI, "inspect", (dir / "a").string(), "--report", (dir / "r.html").string(),
                  "--report-metric", "ground_truth_error", "--quiet"});
  EXPECT_EQ(noTruth.exitCode, 1);
  EXPECT_THAT(noTruth.err, HasSubstr("not measured"));
  EXPECT_FALSE(fs::exists(dir / "r.html"));
  const auto unknown =
      runCommand({TVM_CLI, "inspect", (dir / "a").string(), "--report", (dir / "r.html").string(),
                  "--report-metric", "wobble", "--quiet"});
  EXPECT_EQ(unknown.exitCode, 1);
  EXPECT_THAT(unknown.err, HasSubstr("expected uniformity, outside"));
}

TEST(CliInspectReport, ReportRendersInChromiumWithTheJsonsFigures) {
  const std::string browser = chromium();
  if (browser.empty())
    GTEST_SKIP() << "chromium is not installed (packaging/install-deps.sh --tests installs it): "
                    "the HTML report is not checked in a browser";
  test::ScratchDir dir;
  const fs::path s = sample(dir);
  const fs::path html = dir / "report.html";
  const auto report = runCommand(
      {TVM_CLI, "inspect", s.string(), "--grid", "32", "--report", html.string(), "--quiet"});
  ASSERT_EQ(report.exitCode, 0) << report.err;
  const auto json = nlohmann::json::parse(
      runCommand({TVM_CLI, "inspect", s.string(), "--grid", "32", "--json"}).out);
  const std::string source = readText(html);
  EXPECT_EQ(source.find("http://"), source.find("http://www.w3.org/2000/svg"));  // no fetches
  EXPECT_EQ(source.find("https://"), std::string::npos);
  EXPECT_EQ(source.find("<script"), std::string::npos);

  const std::vector<std::string> headless = {browser, "--headless", "--no-sandbox", "--disable-gpu",
                                             "--user-data-dir=" + (dir / "profile").string()};
  auto dump = headless;
  dump.insert(dump.end(), {"--dump-dom", "file://" + html.string()});
  const auto dom = runCommand(dump);
  ASSERT_EQ(dom.exitCode, 0) << dom.err;
  EXPECT_THAT(dom.out, HasSubstr("Tracking quality: wave"));
  for (const auto& metric : json["center_metrics"]["metrics"])
    EXPECT_THAT(dom.out, HasSubstr("data-metric=\"" + metric["key"].get<std::string>() + "\""));
  for (const char* key : {"DFU mean", "PCA compactness", "cell-volume drift RMS", "Kabsch RMSD RMS",
                          "irregularity", "centers outside"})
    EXPECT_THAT(dom.out, HasSubstr(key));
  size_t checked = 0;
  expectFiguresMatch(dom.out, json, checked);
  EXPECT_GT(checked, 8u * 20u);  // overall, worst centers and every frame's row
  EXPECT_GE(std::count(dom.out.begin(), dom.out.end(), '<'), 100);
  EXPECT_THAT(dom.out, HasSubstr("<svg"));
  EXPECT_THAT(dom.out, HasSubstr("data:image/png;base64,"));  // thumbnails
  // The review is the file's, as it is (escaped), in a section of its own.
  EXPECT_THAT(dom.out, HasSubstr("data-verdict=\"needs-retracking\""));
  EXPECT_THAT(dom.out, HasSubstr("left hand &lt;wobbles&gt;"));
  EXPECT_THAT(dom.out, HasSubstr("No tracking.json"));  // a generated sample is not tracked

  // It renders: a screenshot of the whole page.
  auto shot = headless;
  const fs::path png = dir / "report.png";
  shot.insert(shot.end(), {"--screenshot=" + png.string(), "--window-size=1000,2400",
                           "file://" + html.string()});
  const auto rendered = runCommand(shot);
  ASSERT_EQ(rendered.exitCode, 0) << rendered.err;
  EXPECT_GT(fs::file_size(png), 20000u);

  // Without review.json the section says so and shows nothing made up.
  fs::remove(s / "review.json");
  ASSERT_EQ(runCommand({TVM_CLI, "inspect", s.string(), "--grid", "32", "--report", html.string(),
                        "--quiet"})
                .exitCode,
            0);
  const std::string bare = readText(html);
  EXPECT_THAT(bare, HasSubstr("No review yet"));
  EXPECT_EQ(bare.find("data-verdict"), std::string::npos);
}

}  // namespace
}  // namespace tvm
