// Global refinement on the rigidly rotating pent: it must not worsen the quality measures
// nor the centers' agreement with the known rotation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pipeline/formats/sequence_loader.h"
#include "pipeline/model/error.h"
#include "pipeline/quality/tracking_quality.h"
#include "pipeline/track/refinement.h"
#include "pipeline/track/tracker.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

// RMS over frames 1… and centers of the distance from frame 0's centers rotated by θ_k.
double rotationRmse(const std::vector<Points>& centers) {
  double sum = 0;
  int64_t n = 0;
  for (size_t k = 1; k < centers.size(); ++k) {
    const double theta = static_cast<double>(k) * 2.0 * std::numbers::pi / 49.0;
    const double c = std::cos(theta), s = std::sin(theta);
    for (Eigen::Index i = 0; i < centers[0].rows(); ++i) {
      const double x = centers[0](i, 0), y = centers[0](i, 1), z = centers[0](i, 2);
      const Eigen::Vector3d expected(x * c + z * s, y, -x * s + z * c);
      sum += (centers[k].row(i).cast<double>().transpose() - expected).squaredNorm();
      ++n;
    }
  }
  return std::sqrt(sum / static_cast<double>(n));
}

SequenceQuality measured(Sequence sequence, const std::vector<Points>& centers,
                         const SequenceVoxels& voxels) {
  for (size_t f = 0; f < sequence.frames.size(); ++f)
    sequence.frames[f].centers = centers[f];
  return measureQuality(sequence, voxels.grids);
}

TEST(TrackRefinement, PentDoesNotGetWorse) {
  TVM_REQUIRE_SHARED(folder, "pent");
  Sequence pent = loadSequence(folder);
  pent.frames.resize(13);
  for (Frame& f : pent.frames)
    f.centers.reset(), f.centerTransforms.reset();
  TrackingSettings settings;
  settings.voxelizer.resolution = 64;
  settings.sampling.centers = 200;
  settings.sampling.iterations = 40;
  const SequenceVoxels voxels = voxelizeSequence(pent, settings.voxelizer);
  const TrackingResult tracked = trackVoxels(voxels, settings);
  const RefinementResult refined = refineTracking(voxels, tracked.centers, settings);

  ASSERT_EQ(refined.centers.size(), 13u);
  ASSERT_EQ(refined.kept.size() + refined.dropped.size(), 200u);
  ASSERT_EQ(refined.transforms.size(), 13u);
  EXPECT_LE(refined.energyAfter, refined.energyBefore);
  const SequenceQuality before = measured(pent, tracked.centers, voxels);
  const SequenceQuality after = measured(pent, refined.centers, voxels);
  std::cout << "DFU " << before.meanDfu << " → " << after.meanDfu << ", irregularity "
            << before.irregularity << " → " << after.irregularity << ", PCA "
            << before.pcaCompactness << " → " << after.pcaCompactness << ", rotation RMSE "
            << rotationRmse(tracked.centers) << " → " << rotationRmse(refined.centers)
            << ", dropped " << refined.dropped.size() << ", sweeps " << refined.sweeps << "\n";
  EXPECT_LE(after.meanDfu, before.meanDfu);
  EXPECT_LE(after.irregularity, before.irregularity);
  EXPECT_EQ(after.totalOutside, 0);
  EXPECT_LE(rotationRmse(refined.centers), rotationRmse(tracked.centers));
}

TEST(TrackRefinement, DropsOneOfEachClumpedPair) {
  // Two frames of a 4 × 4 × 4 lattice inside a box of voxels, with center 5 put next to
  // center 6 in both frames: 5 or 6 goes, nobody else.
  GridSpec spec;
  spec.dims = {8, 8, 8};
  spec.voxelSize = 0.25;
  std::vector<std::vector<ZRun>> columns(64, std::vector<ZRun>{{0, 8}});
  SequenceVoxels voxels;
  voxels.grids = {VoxelGrid(spec, columns), VoxelGrid(spec, columns)};
  voxels.voxelSize = 0.25;
  Points lattice(64, 3);
  for (int i = 0; i < 64; ++i)
    lattice.row(i) << 0.25f + 0.5f * (i % 4), 0.25f + 0.5f * ((i / 4) % 4), 0.25f + 0.5f * (i / 16);
  lattice.row(5) = lattice.row(6) + Eigen::RowVector3f(0.05f, 0, 0);
  const RefinementResult r =
      refineTracking(voxels, {lattice, lattice}, TrackingSettings{}, RefinementOptions{});
  ASSERT_EQ(r.dropped.size(), 1u);
  EXPECT_TRUE(r.dropped[0] == 5 || r.dropped[0] == 6);
  EXPECT_EQ(r.kept.size(), 63u);
  EXPECT_EQ(r.centers[1].rows(), 63);
  EXPECT_THROW(refineTracking(voxels, {lattice}, TrackingSettings{}), Error);
}

}  // namespace
}  // namespace tvm
