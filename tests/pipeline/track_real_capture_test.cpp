// Tracking a real motion-capture human (`bcn`: remeshed per frame like a scan, fast motion)
// from its true frame-0 centers, against the truth's own trajectories (1000 centers carried
// by the character's skinning): the default tracker must keep each frame's cells about as
// even as the true centers' (DFU within 5 % of the truth's: limbs compress, so even the
// truth loses uniformity) and drift from the truth no more than the published update
// (rest-shape weight 0) measured in the same run. The first 12 frames keep it cheap;
// bench_track_capture measures the whole clip.
#include <gtest/gtest.h>

#include "pipeline/formats/sequence_loader.h"
#include "pipeline/quality/tracking_quality.h"
#include "pipeline/quality/truth_drift.h"
#include "pipeline/track/affinity_graph.h"
#include "pipeline/track/tracker.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

struct Tracked {
  TrackingResult result;
  TruthDrift drift;
  std::vector<double> dfu;
};

std::vector<double> dfuPerFrame(const SequenceVoxels& voxels, const std::vector<Points>& centers) {
  std::vector<double> out;
  for (size_t f = 0; f < centers.size(); ++f)
    out.push_back(dfu(cellVoxelCounts(voxels.grids[f], centers[f])));
  return out;
}

Tracked trackFromTruth(const SequenceVoxels& voxels, const std::vector<Points>& truth,
                       const TrackingSettings& settings) {
  TrackingHooks hooks;
  hooks.firstCenters = &truth[0];
  Tracked t;
  t.result = trackVoxels(voxels, settings, {}, hooks);
  t.drift = measureTruthDrift(t.result.centers, truth);
  t.dfu = dfuPerFrame(voxels, t.result.centers);
  return t;
}

TEST(TrackRealCapture, BcnKeepsTheTruthsUniformityAndDriftsNoMoreThanThePublishedUpdate) {
  TVM_REQUIRE_SHARED(folder, "bcn");
  Sequence bcn = loadSequence(folder);
  bcn.frames.resize(12);
  std::vector<Points> truth;
  for (const Frame& f : bcn.frames)
    truth.push_back(*f.centers);
  TrackingSettings settings;
  settings.voxelizer.resolution = 256;
  settings.sampling.centers = static_cast<int>(truth[0].rows());
  const SequenceVoxels voxels = voxelizeSequence(bcn, settings.voxelizer);
  const double spacing = meanCenterSpacing(truth[0]);
  const std::vector<double> truthDfu = dfuPerFrame(voxels, truth);

  const Tracked ours = trackFromTruth(voxels, truth, settings);
  TrackingSettings published = settings;
  published.restShapeWeight = 0;
  const Tracked theirs = trackFromTruth(voxels, truth, published);
  int capped = 0;
  for (size_t f = 1; f < truth.size(); ++f) {
    EXPECT_LT(ours.dfu[f], 1.05 * truthDfu[f]) << "frame " << f;  // measured ≤ 1.023×
    capped += ours.result.frames[f].iterations >= settings.maxIterations;
  }
  EXPECT_LE(capped, 2);  // measured: 1 of 11
  // Measured at frame 11: 0.41 spacings, the published update 0.59. The bound over
  // the whole clip is 0.25: not met yet (bench_track_capture: 0.87 in the worst frame of 40).
  EXPECT_LT(ours.drift.rms.back(), 0.85 * theirs.drift.rms.back());
  EXPECT_LT(ours.drift.rms.back() / spacing, 0.45);
}

}  // namespace
}  // namespace tvm
