#include "app/cli/inspect_compare.h"

#include <iomanip>
#include <iostream>

#include "pipeline/formats/sequence_loader.h"
#include "pipeline/model/error.h"

namespace tvm::cli {

namespace {

void checkSameMeshes(const Sequence& a, const Sequence& b, const std::string& folder) {
  if (a.frameCount() != b.frameCount())
    throw Error("inspect --compare: " + folder + " has " + std::to_string(b.frameCount()) +
                " frames, the sequence " + std::to_string(a.frameCount()) +
                " (expected two trackings of the same meshes)");
  for (int f = 0; f < a.frameCount(); ++f)
    if (a.frames[f].vertices.rows() != b.frames[f].vertices.rows() ||
        a.frames[f].triangles.rows() != b.frames[f].triangles.rows())
      throw Error("inspect --compare: " + folder + ": frame " + std::to_string(f) + " has " +
                  std::to_string(b.frames[f].vertices.rows()) + " vertices and " +
                  std::to_string(b.frames[f].triangles.rows()) + " triangles, the sequence's " +
                  std::to_string(a.frames[f].vertices.rows()) + " and " +
                  std::to_string(a.frames[f].triangles.rows()) + " (expected the same meshes)");
  if (!b.hasCenters()) throw Error("inspect --compare: " + folder + " has no centers");
}

}  // namespace

InspectComparison compareWith(const Sequence& a, const InspectMetrics& measuredA,
                              const std::string& folderB, const std::vector<VoxelGrid>& grids,
                              CenterMetricsOptions options, const synth::GroundTruth* skeleton,
                              const std::vector<Points>* givenTruth, const Progress& progress) {
  const Sequence b = loadSequence(folderB);
  checkSameMeshes(a, b, folderB);
  InspectComparison out;
  out.folder = folderB;
  out.name = b.name;
  out.centers = b.centersPerFrame();
  // B's own truth: the skeleton carries B's frame-0 centers; given trajectories fit only B's
  // center count if it is theirs.
  const bool fits =
      givenTruth && !givenTruth->empty() && givenTruth->front().rows() == b.centersPerFrame();
  const std::optional<std::vector<Points>> truth =
      truthTrajectories(b, skeleton, fits ? givenTruth : nullptr);
  options.truth = truth ? &*truth : nullptr;
  out.metrics = measureInspectMetrics(centersOf(b), grids, options, {}, progress);
  out.comparison = compareMetrics(measuredA.table, out.metrics.table);
  return out;
}

void printComparisonText(const InspectMetrics& a, const InspectComparison& b, bool explain) {
  const MetricsComparison& c = b.comparison;
  const double spacing = a.table.meanSpacing > 0 ? a.table.meanSpacing : 1.0;
  std::cout << "\ncompared with " << b.folder << " (B; A is this sequence; distances / A's mean "
            << "spacing)\n"
            << std::left << std::setw(32) << "" << std::right << std::setw(11) << "A"
            << std::setw(11) << "B" << std::setw(11) << "B − A"
            << "\n";
  const auto row = [](const std::string& label, double x, double y) {
    std::cout << std::left << std::setw(32) << label << std::right << std::fixed
              << std::setprecision(4) << std::setw(11) << x << std::setw(11) << y << std::setw(11)
              << y - x << std::defaultfloat << std::setprecision(6) << "\n";
  };
  row("centers per frame", a.table.centers(), b.centers);
  row("DFU mean", c.a.meanDfu, c.b.meanDfu);
  row("DFU max", c.a.maxDfu, c.b.maxDfu);
  row("center-frames outside", static_cast<double>(c.a.totalOutside),
      static_cast<double>(c.b.totalOutside));
  for (CenterMetric m : c.metrics) {
    const double k = info(m).unit == MetricUnit::Distance ? 1.0 / spacing : 1.0;
    row(std::string(info(m).label) + " mean", c.a[m].mean * k, c.b[m].mean * k);
    if (explain) std::cout << "    " << std::string(info(m).explanation) << "\n";
  }
  std::cout << "\nframe   DFU A    DFU B  outside A  outside B\n";
  for (size_t f = 0; f < c.framesA.size(); ++f)
    std::cout << std::right << std::setw(5) << f << std::fixed << std::setprecision(4)
              << std::setw(8) << c.framesA[f].dfu << std::setw(9) << c.framesB[f].dfu
              << std::setw(11) << c.framesA[f].outside << std::setw(11) << c.framesB[f].outside
              << std::defaultfloat << std::setprecision(6) << "\n";
  if (!c.perCenter) std::cout << "(center counts differ: no per-center difference)\n";
}

nlohmann::json comparisonJson(const InspectComparison& b) {
  nlohmann::json out = tvm::comparisonJson(b.comparison);
  out["folder"] = b.folder;
  out["name"] = b.name;
  out["centers_b"] = b.centers;
  return out;
}

}  // namespace tvm::cli
