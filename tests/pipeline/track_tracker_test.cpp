// The tracker on the rigidly rotating pent and prism sequences: the known rotation is the
// reference (tracked centers against frame 0's centers rotated by k · 360/49° about y).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pipeline/edit/kabsch.h"
#include "pipeline/formats/sequence_loader.h"
#include "pipeline/track/tracker.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

Sequence firstFrames(const std::filesystem::path& folder, int count) {
  Sequence sequence = loadSequence(folder);
  sequence.frames.resize(std::min<size_t>(sequence.frames.size(), static_cast<size_t>(count)));
  return sequence;
}

TrackingSettings coarse(int grid, int centers) {
  TrackingSettings settings;
  settings.voxelizer.resolution = grid;
  settings.sampling.centers = centers;
  settings.sampling.iterations = 40;
  return settings;
}

// Root mean square distance of frame k's centers from frame 0's rotated by θ_k.
double rotationRmse(const TrackingResult& result, size_t k) {
  const double theta = static_cast<double>(k) * 2.0 * std::numbers::pi / 49.0;
  const double c = std::cos(theta), s = std::sin(theta);
  const Points& c0 = result.centers[0];
  double sum = 0;
  for (Eigen::Index i = 0; i < c0.rows(); ++i) {
    const double x = c0(i, 0), y = c0(i, 1), z = c0(i, 2);
    const Eigen::Vector3d expected(x * c + z * s, y, -x * s + z * c);
    sum += (result.centers[k].row(i).cast<double>().transpose() - expected).squaredNorm();
  }
  return std::sqrt(sum / c0.rows());
}

// Angle in degrees about y of the rigid fit of all of frame 0's centers to frame k's.
double fittedAngle(const TrackingResult& result, size_t k) {
  const RigidTransform fit = kabsch(result.centers[0], result.centers[k]);
  return std::atan2(fit.rotation(0, 2), fit.rotation(0, 0)) * 180.0 / std::numbers::pi;
}

TEST(TrackTracker, PentCentersFollowTheRotation) {
  TVM_REQUIRE_SHARED(folder, "pent");
  const Sequence pent = firstFrames(folder, 13);  // a quarter turn
  const TrackingResult result = trackSequence(pent, coarse(64, 200));
  ASSERT_EQ(result.centers.size(), 13u);
  // Voxelizing the turned prism is not the turned voxels, so cells reshape by up to a voxel
  // every frame; the centers may wander by about that much. Frame 1 has no velocity to
  // extrapolate and the nearly symmetric volume barely resists a turn, so it lags (the
  // reference's own output lags ≈ 5.5° there); from then on every frame turns by θ.
  const double step = 360.0 / 49.0;
  EXPECT_NEAR(fittedAngle(result, 1), step, 3.0);
  for (size_t k = 1; k < result.centers.size(); ++k) {
    EXPECT_LT(rotationRmse(result, k), 1.5 * result.voxelSize) << "frame " << k;
    if (k >= 3) {
      EXPECT_NEAR(fittedAngle(result, k) - fittedAngle(result, k - 1), step, 0.6) << k;
    }
  }
  // The per-center motion is the rotation about y.
  const double theta = 2.0 * std::numbers::pi / 49.0;
  const RigidTransform& a = result.transforms[5][17];
  EXPECT_NEAR(a.rotation(0, 2), std::sin(theta), 0.02);
  EXPECT_NEAR(a.rotation(1, 1), 1.0, 0.01);
}

TEST(TrackTracker, PrismCentersFollowTheRotation) {
  TVM_REQUIRE_SHARED(folder, "prism");
  const Sequence prism = firstFrames(folder, 13);
  const TrackingResult result = trackSequence(prism, coarse(64, 200));
  for (size_t k = 1; k < result.centers.size(); ++k)
    EXPECT_LT(rotationRmse(result, k), 2.0 * result.voxelSize) << "frame " << k;
}

TEST(TrackTracker, SameSeedGivesIdenticalCenters) {
  TVM_REQUIRE_SHARED(folder, "prism");
  const Sequence prism = firstFrames(folder, 4);
  const TrackingSettings settings = coarse(40, 60);
  const TrackingResult a = trackSequence(prism, settings), b = trackSequence(prism, settings);
  for (size_t k = 0; k < a.centers.size(); ++k)
    EXPECT_EQ(a.centers[k], b.centers[k]) << k;
  TrackingSettings other = settings;
  other.sampling.seed = 99;
  EXPECT_NE(trackSequence(prism, other).centers[0], a.centers[0]);
}

}  // namespace
}  // namespace tvm
