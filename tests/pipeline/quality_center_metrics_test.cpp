// The per-center, per-frame metrics table on constructed cases with known answers (a center
// pushed outside, a jittered trajectory, a collapsed cell, closed forms), and the fast path
// against the straightforward per-frame baseline and brute force.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "pipeline/geometry/trajectory_metrics.h"
#include "pipeline/quality/center_metrics.h"
#include "pipeline/quality/center_metrics_baseline.h"
#include "pipeline/quality/fast_kabsch_rmsd.h"
#include "pipeline/quality/frame_summary.h"
#include "pipeline/quality/nearest_center_counts.h"
#include "pipeline/quality/nearest_other_center.h"
#include "pipeline/quality/neighbourhood_rigidity.h"
#include "pipeline/quality/pca_residual.h"
#include "pipeline/quality/tracking_quality.h"
#include "pipeline/quality/worst_centers.h"
#include "pipeline/track/voxel_cells.h"

namespace tvm {
namespace {

// Voxels of a ball of `radius` voxels (centre at the grid's middle), voxel size 1, origin 0.
VoxelGrid ballGrid(int n, double radius, Eigen::Vector3d shift = Eigen::Vector3d::Zero()) {
  GridSpec spec;
  spec.dims = {n, n, n};
  std::vector<std::vector<ZRun>> columns(static_cast<size_t>(n) * n);
  const Eigen::Vector3d c = Eigen::Vector3d::Constant(n / 2.0) + shift;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      std::vector<uint8_t> flags(static_cast<size_t>(n));
      for (int k = 0; k < n; ++k)
        flags[k] = (spec.voxelCenter(i, j, k) - c).norm() <= radius;
      columns[static_cast<size_t>(i) + static_cast<size_t>(n) * j] = runsFromFlags(flags);
    }
  return VoxelGrid(spec, columns);
}

// A row of voxels 0 … n−1 along x (centres at 0.5, 1.5, …).
VoxelGrid rowGrid(int n) {
  GridSpec spec;
  spec.dims = {n, 1, 1};
  std::vector<std::vector<ZRun>> columns(static_cast<size_t>(n), {{0, 1}});
  return VoxelGrid(spec, columns);
}

Points randomPoints(int count, const Eigen::Vector3f& centre, float radius, uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> u(-1, 1);
  Points p(count, 3);
  for (int i = 0; i < count;) {
    const Eigen::Vector3f v(u(random), u(random), u(random));
    if (v.norm() > 1) continue;
    p.row(i++) = (centre + radius * v).transpose();
  }
  return p;
}

std::vector<int64_t> bruteForceCounts(const VoxelGrid& grid, const Points& centers) {
  std::vector<int64_t> counts(static_cast<size_t>(centers.rows()), 0);
  const Points voxels = grid.occupiedCenters();
  for (Eigen::Index v = 0; v < voxels.rows(); ++v) {
    float best = INFINITY;
    Eigen::Index winner = -1;
    for (Eigen::Index c = 0; c < centers.rows(); ++c) {
      const float dx = voxels(v, 0) - centers(c, 0), dy = voxels(v, 1) - centers(c, 1),
                  dz = voxels(v, 2) - centers(c, 2);
      float d = dx * dx;
      d += dy * dy;
      d += dz * dz;
      if (d < best) best = d, winner = c;
    }
    ++counts[winner];
  }
  return counts;
}

TEST(QualityCenterMetrics, CellCountsAreTheNearestCentersCells) {
  const VoxelGrid grid = ballGrid(40, 17.3);
  for (int K : {1, 7, 150, 900}) {
    const Points centers = randomPoints(K, Eigen::Vector3f::Constant(20), 18, 17u + K);
    const std::vector<int64_t> counts = nearestCenterCounts(grid, centers);
    EXPECT_EQ(counts, bruteForceCounts(grid, centers)) << K;
    EXPECT_EQ(counts, cellVoxelCounts(grid, centers)) << K;  // the k-d tree's cells
  }
  // Centers far outside the grid, and exact ties (a lattice: the lower index wins).
  Points far(2, 3);
  far << -50, 20, 20, 90, 20, 20;
  EXPECT_EQ(nearestCenterCounts(grid, far), bruteForceCounts(grid, far));
  Points lattice(8, 3);
  for (int i = 0; i < 8; ++i)
    lattice.row(i) << 10.0f + 20.0f * (i & 1), 10.0f + 20.0f * ((i >> 1) & 1),
        10.0f + 20.0f * (i >> 2);
  EXPECT_EQ(nearestCenterCounts(grid, lattice), bruteForceCounts(grid, lattice));
}

TEST(QualityCenterMetrics, NearestOtherCenterIsBruteForces) {
  const auto brute = [](const Points& c) {
    std::vector<float> d(static_cast<size_t>(c.rows()), INFINITY);
    for (Eigen::Index i = 0; i < c.rows(); ++i)
      for (Eigen::Index j = 0; j < c.rows(); ++j)
        if (j != i) {
          const float dx = c(i, 0) - c(j, 0), dy = c(i, 1) - c(j, 1), dz = c(i, 2) - c(j, 2);
          d[i] = std::min(d[i], dx * dx + dy * dy + dz * dz);
        }
    for (float& v : d)
      v = std::sqrt(v);
    return d;
  };
  Points ball = randomPoints(700, Eigen::Vector3f(3, -2, 1), 5, 21);
  ball.row(5) = ball.row(9);  // coincident: 0
  Points flat = randomPoints(300, Eigen::Vector3f::Zero(), 1, 22);
  flat.col(2).setZero();
  Points line(50, 3);
  for (int i = 0; i < 50; ++i)
    line.row(i) << 0.37f * static_cast<float>(i * i % 17), 0, 0;
  Points spread = randomPoints(200, Eigen::Vector3f::Zero(), 1, 23);
  spread.row(0) << 1000, 0, 0;  // one far outlier stretches the box
  for (const Points* p : {&ball, &flat, &line, &spread}) {
    EXPECT_EQ(nearestOtherDistances(*p), brute(*p));
    // A hint only bounds the search: a good one, a poor one (the next center), none (−1).
    const auto neighbours = nearestNeighbourhoods(*p, 2);
    std::vector<int> good, poor, none(static_cast<size_t>(p->rows()), -1);
    for (Eigen::Index i = 0; i < p->rows(); ++i) {
      good.push_back(neighbours[i].back());
      poor.push_back(static_cast<int>((i + 1) % p->rows()));
    }
    EXPECT_EQ(nearestOtherDistances(*p, good), brute(*p));
    EXPECT_EQ(nearestOtherDistances(*p, poor), brute(*p));
    EXPECT_EQ(nearestOtherDistances(*p, none), brute(*p));
  }
  EXPECT_TRUE(nearestOtherDistances(Points(1, 3)).empty());
}

TEST(QualityCenterMetrics, FastKabschRmsdEqualsTheSvdFit) {
  std::mt19937 random(5);
  std::normal_distribution<float> noise(0, 0.05f);
  const Points from = randomPoints(300, Eigen::Vector3f(1, 2, 3), 2, 9);
  const Eigen::Matrix3f R =
      Eigen::AngleAxisf(1.1f, Eigen::Vector3f(0.3f, -0.8f, 0.5f).normalized()).toRotationMatrix();
  Points to(from.rows(), 3);
  for (Eigen::Index i = 0; i < from.rows(); ++i)
    to.row(i) = (R * from.row(i).transpose() + Eigen::Vector3f(0.5f, -1, 2)).transpose() +
                Eigen::RowVector3f(noise(random), noise(random), noise(random));
  const auto neighbourhoods = nearestNeighbourhoods(from, 10);
  const std::vector<double> svd = kabschRmsd(from, to, neighbourhoods);
  for (size_t i = 0; i < neighbourhoods.size(); ++i)
    EXPECT_NEAR(fastKabschRmsd(from, to, neighbourhoods[i]), svd[i], 1e-6) << i;
  // A rigid motion: 0; a reflection is not a rotation: the fit leaves a residual.
  Points moved(from.rows(), 3), mirrored = from;
  for (Eigen::Index i = 0; i < from.rows(); ++i)
    moved.row(i) = (R * from.row(i).transpose()).transpose();
  mirrored.col(0) *= -1;
  const std::vector<int> rows = {0, 1, 2, 3, 4, 5, 6, 7};
  EXPECT_NEAR(fastKabschRmsd(from, moved, rows), 0.0, 1e-5);
  EXPECT_NEAR(fastKabschRmsd(from, mirrored, rows), kabschRmsd(from, mirrored, {rows})[0], 1e-6);
  EXPECT_GT(fastKabschRmsd(from, mirrored, rows), 0.1);
}

// Three centers on a row of 12 voxels: even cells in frame 0; in frame 1 center 1 slides next
// to center 2 and center 2 leaves the volume, its cell collapsing to nothing.
TEST(QualityCenterMetrics, CollapsedCellAndCenterOutsideByHand) {
  std::vector<VoxelGrid> grids(2, rowGrid(12));
  std::vector<Points> centers(2, Points(3, 3));
  centers[0] << 2, 0.5, 0.5, 6, 0.5, 0.5, 10, 0.5, 0.5;
  centers[1] << 2, 0.5, 0.5, 9.9, 0.5, 0.5, 30, 0.5, 0.5;
  CenterMetricsOptions options;
  options.rigidityNeighbours = 3;
  options.pcaComponents = 1;
  const CenterMetricsTable t = measureCenterMetrics(centers, grids, options);
  for (int i = 0; i < 3; ++i) {
    EXPECT_FLOAT_EQ(t.at(CenterMetric::Uniformity, 0, i), 0.0f);
    EXPECT_EQ(t.cellVoxels[i], 4);
  }
  // Cells of frame 1: x < 5.95 (6 voxels), 5.95 … 19.95 (6), none. Mean 4.
  EXPECT_EQ(t.cellVoxels[3], 6);
  EXPECT_EQ(t.cellVoxels[4], 6);
  EXPECT_EQ(t.cellVoxels[5], 0);
  EXPECT_FLOAT_EQ(t.at(CenterMetric::Uniformity, 1, 0), 0.5f);
  EXPECT_FLOAT_EQ(t.at(CenterMetric::Uniformity, 1, 2), -1.0f);
  EXPECT_FLOAT_EQ(t.at(CenterMetric::CellVolumeDrift, 1, 2), -1.0f);  // same total: the share
  EXPECT_FLOAT_EQ(t.at(CenterMetric::Outside, 1, 2), 1.0f);
  EXPECT_FLOAT_EQ(t.at(CenterMetric::Outside, 1, 1), 0.0f);
  // Nearest distances 7.9, 7.9, 20.1.
  EXPECT_NEAR(t.at(CenterMetric::Irregularity, 1, 0), 7.9 / (35.9 / 3) - 1, 1e-5);
  EXPECT_NEAR(t.at(CenterMetric::Irregularity, 1, 2), 20.1 / (35.9 / 3) - 1, 1e-5);
  EXPECT_NEAR(t.at(CenterMetric::Irregularity, 0, 0), 0.0, 1e-6);
  const std::vector<FrameSummary> frames = summarizeFrames(t);
  EXPECT_EQ(frames[1].outside, 1);
  EXPECT_NEAR(frames[1].dfu, dfu({6, 6, 0}), 1e-6);
  EXPECT_NEAR(frames[1][CenterMetric::Uniformity].max, 1.0, 1e-6);
  EXPECT_EQ(frames[1][CenterMetric::Uniformity].maxCenter, 2);
  const auto worst = worstCenters(t, CenterMetric::Outside, 1);
  ASSERT_EQ(worst.size(), 1u);
  EXPECT_EQ(worst[0].center, 2);
  EXPECT_EQ(worst[0].frame, 1);
  // Worst magnitudes per center 0.5, 0.5, 1 (uniformity): the quantiles by rank.
  EXPECT_FLOAT_EQ(worstQuantile(t, CenterMetric::Uniformity, 0.0), 0.5f);
  EXPECT_FLOAT_EQ(worstQuantile(t, CenterMetric::Uniformity, 1.0), 1.0f);
  const MetricsOverall s = summarizeSequence(t, frames);
  EXPECT_EQ(s.totalOutside, 1);
  EXPECT_EQ(s.maxFrame[index(CenterMetric::Uniformity)], 1);
}

// Centers translating at constant velocity, one of them knocked by δ in frame 4: its
// trajectory's second difference is δ, −2δ, δ in frames 3, 4, 5 and 0 elsewhere.
TEST(QualityCenterMetrics, JitteredTrajectoryByHand) {
  const int F = 9, K = 40;
  const Points first = randomPoints(K, Eigen::Vector3f::Constant(20), 12, 3);
  std::vector<Points> centers(F);
  std::vector<VoxelGrid> grids;
  const Eigen::RowVector3f velocity(0.5f, 0.25f, 0);
  const Eigen::RowVector3f delta(0, 0, 0.75f);
  for (int f = 0; f < F; ++f) {
    centers[f] = first.rowwise() + static_cast<float>(f) * velocity;
    grids.push_back(ballGrid(40, 15, (f * velocity.transpose()).cast<double>()));
  }
  centers[4].row(5) += delta;
  std::vector<Points> truth = centers;
  truth[4].row(5) -= delta;  // the truth does not jitter
  CenterMetricsOptions options;
  options.truth = &truth;
  const CenterMetricsTable t = measureCenterMetrics(centers, grids, options);
  const float d = delta.norm();
  EXPECT_NEAR(t.at(CenterMetric::Smoothness, 4, 5), 2 * d, 1e-4);
  EXPECT_NEAR(t.at(CenterMetric::Smoothness, 3, 5), d, 1e-4);
  EXPECT_NEAR(t.at(CenterMetric::Smoothness, 5, 5), d, 1e-4);
  EXPECT_NEAR(t.at(CenterMetric::Smoothness, 6, 5), 0, 1e-4);
  EXPECT_NEAR(t.at(CenterMetric::Smoothness, 4, 6), 0, 1e-4);
  EXPECT_EQ(t.at(CenterMetric::Smoothness, 0, 5), 0.0f);  // the ends have no second difference
  EXPECT_NEAR(t.at(CenterMetric::GroundTruthError, 4, 5), d, 1e-5);
  EXPECT_NEAR(t.at(CenterMetric::GroundTruthError, 3, 5), 0, 1e-5);
  // Only neighbourhoods holding center 5 stop moving rigidly, into frame 4 and out of it.
  const auto neighbourhoods = nearestNeighbourhoods(first, 10);
  for (int i = 0; i < K; ++i) {
    const bool holds5 =
        std::find(neighbourhoods[i].begin(), neighbourhoods[i].end(), 5) != neighbourhoods[i].end();
    for (int f = 1; f < F; ++f) {
      if (holds5 && (f == 4 || f == 5))
        EXPECT_GT(t.at(CenterMetric::KabschRmsd, f, i), 0.01f) << i << " " << f;
      else
        EXPECT_NEAR(t.at(CenterMetric::KabschRmsd, f, i), 0, 2e-4) << i << " " << f;
    }
  }
  const auto worst = worstCenters(t, CenterMetric::Smoothness, 3);
  EXPECT_EQ(worst[0].center, 5);
  EXPECT_EQ(worst[0].frame, 4);
  EXPECT_NEAR(worst[0].value, 2 * d, 1e-4);
  // Moving with the volume, cells keep their share: no drift beyond voxel rounding.
  const std::vector<FrameSummary> frames = summarizeFrames(t);
  EXPECT_NEAR(frames[0][CenterMetric::CellVolumeDrift].max, 0, 1e-9);
  EXPECT_NEAR(frames[0].dfu, dfu(cellVoxelCounts(grids[0], centers[0])), 1e-6);
}

TEST(QualityCenterMetrics, PcaResidualIsWhereCompactnessLies) {
  // A rigid turn: every trajectory is R(f) p_i, rank 3 once means are removed.
  const int F = 12, K = 50;
  const Points first = randomPoints(K, Eigen::Vector3f(1, 0, 0), 1, 4);
  std::vector<Points> frames(F);
  for (int f = 0; f < F; ++f) {
    const Eigen::Matrix3f R =
        Eigen::AngleAxisf(0.2f * f, Eigen::Vector3f::UnitY()).toRotationMatrix();
    frames[f] = (first * R.transpose()).eval();
  }
  const PcaResidual rigid = pcaResidual(frames, 3);
  EXPECT_LT(rigid.percent(), 1e-8);
  // One center knocked in one frame: the residual is largest there.
  frames[7].row(11) += Eigen::RowVector3f(0, 0.3f, 0);
  const PcaResidual knocked = pcaResidual(frames, 3);
  const auto top = std::max_element(knocked.distance.begin(), knocked.distance.end());
  EXPECT_EQ(top - knocked.distance.begin(), 7 * K + 11);
  EXPECT_NEAR(knocked.percent(), pcaCompactness(frames, 3), 1e-6);
  const PcaResidual full = pcaResidualByFullEigensolver(frames, 3);
  EXPECT_NEAR(knocked.residualEnergy, full.residualEnergy, 1e-9 * full.energy);
  for (size_t n = 0; n < full.distance.size(); ++n)
    ASSERT_NEAR(knocked.distance[n], full.distance[n], 1e-5) << n;
  // More frames than centers: the other Gram matrix.
  frames.resize(F);
  std::vector<Points> few(frames);
  for (Points& p : few)
    p.conservativeResize(4, 3);
  EXPECT_NEAR(pcaResidual(few, 2).percent(), pcaCompactness(few, 2), 1e-6);
}

TEST(QualityCenterMetrics, FastPathEqualsThePerFrameBaseline) {
  const int F = 7, K = 120;
  std::mt19937 random(11);
  std::normal_distribution<float> jitter(0, 0.3f);
  std::vector<Points> centers(F);
  std::vector<VoxelGrid> grids;
  centers[0] = randomPoints(K, Eigen::Vector3f::Constant(24), 15, 8);
  for (int f = 0; f < F; ++f) {
    if (f > 0) {
      centers[f] = centers[f - 1];
      for (Eigen::Index i = 0; i < K; ++i)
        centers[f].row(i) +=
            Eigen::RowVector3f(0.4f + jitter(random), jitter(random), jitter(random));
    }
    grids.push_back(ballGrid(48, 16 + 0.3 * f, Eigen::Vector3d(0.4 * f, 0, 0)));
  }
  centers[3].row(9) << 100, 100, 100;  // far outside
  std::vector<Points> truth = centers;
  for (Points& p : truth)
    p.array() += 0.1f;
  CenterMetricsOptions options;
  options.truth = &truth;
  options.pcaComponents = 4;
  const CenterMetricsTable fast = measureCenterMetrics(centers, grids, options);
  const CenterMetricsTable base = measureCenterMetricsBaseline(centers, grids, options);
  EXPECT_EQ(fast.cellVoxels, base.cellVoxels);
  EXPECT_EQ(fast.frameVoxels, base.frameVoxels);
  EXPECT_EQ(fast.available(), base.available());
  EXPECT_EQ(fast.available().size(), 8u);
  for (CenterMetric m : base.available())
    for (int f = 0; f < F; ++f)
      for (int i = 0; i < K; ++i)
        ASSERT_NEAR(fast.at(m, f, i), base.at(m, f, i), 2e-5 * (1 + std::abs(base.at(m, f, i))))
            << info(m).key << " frame " << f << " center " << i;
  EXPECT_NEAR(fast.pcaPercent(), pcaCompactness(centers, 4), 1e-6);
  EXPECT_DOUBLE_EQ(fast.meanSpacing, base.meanSpacing);
}

TEST(QualityCenterMetrics, ProgressCancelsAndMismatchesAreErrors) {
  std::vector<Points> centers(40, randomPoints(10, Eigen::Vector3f::Constant(8), 4, 1));
  std::vector<VoxelGrid> grids(40, ballGrid(16, 6));
  int calls = 0;
  EXPECT_THROW(measureCenterMetrics(centers, grids, {},
                                    [&](double, std::string_view) { return ++calls < 2; }),
               Cancelled);
  std::vector<double> seen;
  measureCenterMetrics(centers, grids, {}, [&](double f, std::string_view) {
    seen.push_back(f);
    return true;
  });
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_EQ(seen.back(), 1.0);
  grids.pop_back();
  EXPECT_THROW(measureCenterMetrics(centers, grids), Error);
  EXPECT_THROW(measureCenterMetrics({}, {}), Error);
}

}  // namespace
}  // namespace tvm
