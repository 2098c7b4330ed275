// The tracker on the rigidly rotating pent and prism sequences: the known rotation is the
// reference (tracked centers against frame 0's centers rotated by k · 360/49° about y).
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <numbers>

#include "pipeline/formats/sequence_loader.h"
#include "pipeline/geometry/kabsch.h"
#include "pipeline/quality/tracking_quality.h"
#include "pipeline/track/tracker.h"
#include "support/test_paths.h"
#include "synth/humanoid_generator.h"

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
      // Every frame turns by θ, give or take catching up on frame 1's lag: the lag behind
      // the truth never grows by more than 0.6° a frame (the elastic term closes it by ~0.7°
      // a frame on frames 3–5; the published update keeps it).
      const double lag = std::abs(fittedAngle(result, k) - static_cast<double>(k) * step);
      const double lagBefore =
          std::abs(fittedAngle(result, k - 1) - static_cast<double>(k - 1) * step);
      EXPECT_LT(lag - lagBefore, 0.6) << k;
      EXPECT_NEAR(fittedAngle(result, k) - fittedAngle(result, k - 1), step, 1.0) << k;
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

// RMS over centers and frames (voxel sizes) of the trajectories' part beyond their best
// rank-r approximation (K × 3F, centered). A rigid motion's trajectories are linear in the
// frame-0 positions, so for the truth this is 0 from r = 3 on; what is left is what the
// centers did besides moving with the body.
double residualBeyondRank(const TrackingResult& result, int rank) {
  const Eigen::Index K = result.centers[0].rows(),
                     F = static_cast<Eigen::Index>(result.centers.size());
  Eigen::MatrixXd X(K, 3 * F);
  for (Eigen::Index f = 0; f < F; ++f)
    X.middleCols(3 * f, 3) = result.centers[static_cast<size_t>(f)].cast<double>();
  X.rowwise() -= X.colwise().mean();
  const Eigen::VectorXd sigma = Eigen::BDCSVD<Eigen::MatrixXd>(X).singularValues();
  return std::sqrt(sigma.tail(sigma.size() - rank).squaredNorm() / static_cast<double>(K * F)) /
         result.voxelSize;
}

TEST(TrackTracker, PentCentersMoveRigidlyUpToVoxelNoise) {
  TVM_REQUIRE_SHARED(folder, "pent");
  // Remeshing moves pent's corners by up to 2 voxels from frame to frame and the cells of the
  // rim by up to a voxel. The previous-frame ARAP term keeps whatever noise a frame took in,
  // so the centers random-walk; the elastic term keeps every neighbourhood at frame 0's shape.
  const TrackingSettings settings = coarse(64, 200);
  const SequenceVoxels voxels = voxelizeSequence(firstFrames(folder, 16), settings.voxelizer);
  const TrackingResult tracked = trackVoxels(voxels, settings);
  TrackingSettings published = settings;
  published.restShapeWeight = 0;
  const TrackingResult plastic = trackVoxels(voxels, published);
  // The truth's residual is 0; the elastic tracker's stays well under a voxel's noise
  // (measured 0.057 voxel), the published method's (λ = 0) does not (0.27): this can fail.
  EXPECT_LT(residualBeyondRank(tracked, 3), 0.15);
  EXPECT_GT(residualBeyondRank(plastic, 3), 0.15);
  // Without the drift, the centers follow the true rotation more closely too.
  for (size_t k = 1; k < tracked.centers.size(); ++k)
    EXPECT_LT(rotationRmse(tracked, k), 1.0 * tracked.voxelSize) << "frame " << k;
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

// Frames [first, first + count) of a sequence.
Sequence framesOf(const std::filesystem::path& folder, size_t first, size_t count) {
  Sequence sequence = loadSequence(folder);
  sequence.frames.erase(sequence.frames.begin(), sequence.frames.begin() + first);
  sequence.frames.resize(count);
  return sequence;
}

// Genus of a closed triangle mesh from χ = V − E + F = V − F/2 = 2 − 2g (one component).
long genus(const Frame& frame) {
  return 1 - (frame.vertices.rows() - frame.triangles.rows() / 2) / 2;
}

// The tracked sequence's centers, outside counted on the tracker's own grids.
int64_t centersOutsideOnTheirGrids(const Sequence& input, const TrackingSettings& settings) {
  const SequenceVoxels voxels = voxelizeSequence(input, settings.voxelizer);
  const TrackingResult result = trackVoxels(voxels, settings);
  int64_t outside = 0;
  for (size_t f = 0; f < result.centers.size(); ++f)
    outside += static_cast<int64_t>(centersOutside(voxels.grids[f], result.centers[f]).size());
  return outside;
}

TEST(TrackTracker, CollisionTracksThroughTheMergeWithNoCenterOutside) {
  TVM_REQUIRE_SHARED(folder, "collision");
  // Frames 12–31: the two bodies approach, merge at 18 and separate again at 27 (README).
  const Sequence collision = framesOf(folder, 12, 20);
  EXPECT_EQ(centersOutsideOnTheirGrids(collision, coarse(48, 120)), 0);
}

TEST(TrackTracker, GearsTracksThroughGenusChangesWithNoCenterOutside) {
  TVM_REQUIRE_SHARED(folder, "gears");
  const Sequence gears = framesOf(folder, 0, 16);
  // The window must hold a genus change, or the test would not test one.
  long low = genus(gears.frames[0]), high = low;
  for (const Frame& f : gears.frames) {
    low = std::min(low, genus(f));
    high = std::max(high, genus(f));
  }
  ASSERT_LT(low, high) << "no genus change in the first 16 frames";
  EXPECT_EQ(centersOutsideOnTheirGrids(gears, coarse(48, 120)), 0);
}

// The first `tracked` frames of a generated sample, without centers.
Sequence wavingHumanoid(const synth::SynthSample& sample, size_t tracked) {
  Sequence sequence;
  sequence.name = "wave";
  // Built in place: GCC 12 sees a moved Frame's optionals as maybe uninitialized.
  sequence.frames.resize(tracked);
  for (size_t f = 0; f < tracked; ++f) {
    sequence.frames[f].vertices = sample.meshes[f].vertices;
    sequence.frames[f].triangles = sample.meshes[f].triangles;
  }
  return sequence;
}

// A generated waving humanoid (4000 vertices) whose clip spans `clipFrames` frames (fewer:
// faster motion per frame).
synth::SynthSample wavingSample(int clipFrames) {
  synth::SynthOptions options;
  options.clip = synth::Clip::Wave;
  options.frames = clipFrames;
  options.vertices = 4000;
  return synth::synthesize(options);
}

TEST(TrackTracker, HumanoidDriftFromTheSkeletonIsBounded) {
  // 120 clip frames (the README sample) give a capture's motion per frame; 12 are tracked.
  const synth::SynthSample sample = wavingSample(120);
  Sequence sequence = wavingHumanoid(sample, 12);
  const TrackingSettings settings = coarse(64, 150);
  const SequenceVoxels voxels = voxelizeSequence(sequence, settings.voxelizer);
  const TrackingResult result = trackVoxels(voxels, settings);
  for (size_t f = 0; f < sequence.frames.size(); ++f) {
    sequence.frames[f].centers = result.centers[f];
    sequence.frames[f].centerTransforms = result.transforms[f];
  }
  QualityOptions q;
  q.truth = sample.truth.get();
  const SequenceQuality quality = measureQuality(sequence, voxels.grids, q);
  ASSERT_TRUE(quality.hasGroundTruth);
  ASSERT_TRUE(quality.hasTransformError);
  // Reported per frame, growing from 0 in frame 0 (the centers are where the truth starts).
  EXPECT_EQ(quality.frames[0].groundTruthMse, 0.0);
  EXPECT_GT(quality.frames.back().groundTruthMse, 0.0);
  // Bounded: the centers stay within a voxel of where the skeleton carries them (cells
  // reshape by up to a voxel between independently surfaced frames), their motion over their
  // cells within half a voxel of the true motion, and by the last frame the drift is a small
  // part of how far the body moved (measured: 0.78 voxel of drift after the hand moved 21).
  const double a = result.voxelSize;
  for (size_t f = 0; f < quality.frames.size(); ++f) {
    EXPECT_LT(std::sqrt(quality.frames[f].groundTruthMse), 1.0 * a) << "frame " << f;
    EXPECT_LT(std::sqrt(quality.frames[f].transformError), 0.5 * a) << "frame " << f;
    EXPECT_LE(quality.frames[f].outside, 2) << "frame " << f;  // of 150
  }
  const size_t last = sequence.frames.size() - 1;
  const Points carried =
      synth::mapPoints(*sample.truth, 0, static_cast<int>(last), result.centers[0]);
  const double motion = std::sqrt((carried - result.centers[0]).rowwise().squaredNorm().mean());
  EXPECT_LT(std::sqrt(quality.frames[last].groundTruthMse), 0.5 * motion);
}

// The elastic term (frame 0's shape of each neighbourhood) must not fight a body that really
// deforms. On the waving humanoid, added to the update as a third term and held everywhere,
// it keeps the cells of bending parts from re-spreading (DFU up by two thirds at grid 512);
// the default (blended into the shape prior, fading where a neighbourhood deforms) must
// sample as evenly as the published update. Measured here: default 0.241, published 0.253,
// added and held everywhere > 1.1 × published (the deformation needs the whole clip).
TEST(TrackTracker, ElasticTermLetsGoWhereTheBodyDeforms) {
  const Sequence sequence = wavingHumanoid(wavingSample(30), 30);
  TrackingSettings settings = coarse(192, 600);
  const SequenceVoxels voxels = voxelizeSequence(sequence, settings.voxelizer);
  auto meanDfu = [&](const TrackingSettings& s) {
    const TrackingResult result = trackVoxels(voxels, s);
    Sequence tracked = sequence;
    for (size_t f = 0; f < tracked.frames.size(); ++f)
      tracked.frames[f].centers = result.centers[f];
    return measureQuality(tracked, voxels.grids, {}).meanDfu;
  };
  TrackingSettings published = settings, heldEverywhere = settings;
  published.restShapeWeight = 0;
  heldEverywhere.restShapeTolerance = std::numeric_limits<double>::infinity();
  heldEverywhere.restShapeBlend = false;
  const double ours = meanDfu(settings), plain = meanDfu(published), held = meanDfu(heldEverywhere);
  EXPECT_LE(ours, 1.1 * plain);
  EXPECT_GT(held, 1.1 * plain);  // the case the tolerance is for: without it this fails
}

}  // namespace
}  // namespace tvm
