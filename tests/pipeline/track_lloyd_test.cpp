#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "enum_names_checks.h"
#include "pipeline/track/coarse_voxels.h"
#include "pipeline/track/lloyd_sampling.h"
#include "pipeline/track/parity_voxelizer.h"
#include "pipeline/track/tracking_settings.h"
#include "track_test_helpers.h"

namespace tvm {
namespace {

VoxelSet torusVoxels(int resolution = 48) {
  const Mesh torus = test::torusMesh(1.0, 0.4, 40, 20);
  return voxelSetOf(voxelizeByParity(torus, gridSpecForMesh(torus, resolution)));
}

TEST(TrackLloyd, SameSeedSameCentersOtherSeedOtherCenters) {
  const VoxelSet voxels = torusVoxels();
  LloydOptions options;
  options.centers = 60;
  options.iterations = 20;
  const LloydResult a = lloydSample(voxels, options), b = lloydSample(voxels, options);
  EXPECT_EQ(a.centers, b.centers);
  options.seed = 2;
  EXPECT_NE(lloydSample(voxels, options).centers, a.centers);
}

TEST(TrackLloyd, CentersAreInsideAndCellsBalanced) {
  const Mesh torus = test::torusMesh(1.0, 0.4, 40, 20);
  const VoxelGrid grid = voxelizeByParity(torus, gridSpecForMesh(torus, 48));
  const VoxelSet voxels = voxelSetOf(grid);
  LloydOptions options;
  options.centers = 60;
  options.iterations = 40;
  const LloydResult result = lloydSample(voxels, options);
  ASSERT_EQ(result.centers.rows(), 60);
  const GridSpec& s = grid.spec();
  for (Eigen::Index c = 0; c < result.centers.rows(); ++c) {
    const Eigen::Vector3d g =
        (result.centers.row(c).cast<double>().transpose() - s.origin) / s.voxelSize;
    EXPECT_TRUE(grid.inside(static_cast<int>(std::floor(g.x())),
                            static_cast<int>(std::floor(g.y())),
                            static_cast<int>(std::floor(g.z()))))
        << "center " << c;
  }
  // Cells by brute-force nearest center; a Lloyd-relaxed sampling has similar cell sizes,
  // random seeds alone do not.
  const auto dfu = [&](const Points& centers) {
    std::vector<double> count(static_cast<size_t>(centers.rows()), 0);
    for (Eigen::Index v = 0; v < voxels.centers.rows(); ++v) {
      Eigen::Index best;
      (centers.rowwise() - voxels.centers.row(v)).rowwise().squaredNorm().minCoeff(&best);
      count[best] += 1;
    }
    double mean = 0, var = 0;
    for (double n : count)
      mean += n / count.size();
    for (double n : count)
      var += (n - mean) * (n - mean) / count.size();
    return std::sqrt(var) / mean;
  };
  options.iterations = 0;
  const double seeded = dfu(lloydSample(voxels, options).centers);
  const double relaxed = dfu(result.centers);
  EXPECT_LT(relaxed, 0.15);
  EXPECT_LT(relaxed, 0.5 * seeded);
}

// Every voxel of a w × h × d box (unit voxels, origin 0): a convex volume, so every cell
// centroid is inside and a converged sampling has every center on its centroid.
VoxelSet boxVoxels(int w, int h, int d) {
  VoxelSet set;
  set.spec.origin = Eigen::Vector3d::Zero();
  set.spec.voxelSize = 1.0;
  set.spec.dims = Eigen::Vector3i(w, h, d);
  set.coords.resize(static_cast<Eigen::Index>(w) * h * d, 3);
  set.centers.resize(set.coords.rows(), 3);
  Eigen::Index v = 0;
  for (int k = 0; k < d; ++k)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i, ++v) {
        set.coords.row(v) << i, j, k;
        set.centers.row(v) << i + 0.5f, j + 0.5f, k + 0.5f;
      }
  return set;
}

// Largest distance from a center to the centroid of its cell, cells by brute force.
double largestCentroidOffset(const VoxelSet& voxels, const Points& centers) {
  std::vector<Eigen::Vector3d> sum(static_cast<size_t>(centers.rows()), Eigen::Vector3d::Zero());
  std::vector<int> count(static_cast<size_t>(centers.rows()), 0);
  for (Eigen::Index v = 0; v < voxels.centers.rows(); ++v) {
    Eigen::Index best;
    (centers.rowwise() - voxels.centers.row(v)).rowwise().squaredNorm().minCoeff(&best);
    sum[best] += voxels.centers.row(v).cast<double>().transpose();
    count[best] += 1;
  }
  double worst = 0;
  for (Eigen::Index c = 0; c < centers.rows(); ++c)
    if (count[c] > 0)
      worst =
          std::max(worst, (centers.row(c).cast<double>().transpose() - sum[c] / count[c]).norm());
  return worst;
}

TEST(TrackLloyd, DefaultsConvergeToACentroidalTessellation) {
  // Tracking finishes whatever relaxation the sampling leaves undone, as drift (on pent the
  // reference's 100 steps leave 1.5 voxels RMS of it): the defaults run until centers settle
  // on their cells' centroids.
  const VoxelSet voxels = boxVoxels(30, 24, 18);
  LloydOptions options;
  options.centers = 80;
  const LloydResult result = lloydSample(voxels, options);
  EXPECT_LT(result.iterations, options.iterations);                // stopped by the tolerance
  EXPECT_LT(largestCentroidOffset(voxels, result.centers), 0.01);  // voxels
}

// Index of the nearest center (smallest squared float distance, then index), by brute force.
int32_t nearestCenter(const float* p, const Points& centers) {
  int32_t best = 0;
  float bestD2 = INFINITY;
  for (Eigen::Index c = 0; c < centers.rows(); ++c) {
    const float dx = p[0] - centers(c, 0), dy = p[1] - centers(c, 1), dz = p[2] - centers(c, 2);
    const float d2 = dx * dx + dy * dy + dz * dz;
    if (d2 < bestD2) best = static_cast<int32_t>(c), bestD2 = d2;
  }
  return best;
}

// The brute-force figures of a sampling: DFU of the cells' voxel counts, E_U against the
// cells' centroids, and whether every center's voxel is one of the set's.
struct Figures {
  double dfu = 0, energy = 0;
  int outside = 0;
};
Figures figuresOf(const VoxelSet& voxels, const Points& centers) {
  const Eigen::Index K = centers.rows();
  std::vector<Eigen::Vector3d> sum(static_cast<size_t>(K), Eigen::Vector3d::Zero());
  std::vector<double> count(static_cast<size_t>(K), 0);
  std::map<std::array<int, 3>, bool> inside;
  for (Eigen::Index v = 0; v < voxels.centers.rows(); ++v) {
    const int32_t c = nearestCenter(voxels.centers.row(v).data(), centers);
    sum[c] += voxels.centers.row(v).cast<double>().transpose();
    count[c] += 1;
    inside[{voxels.coords(v, 0), voxels.coords(v, 1), voxels.coords(v, 2)}] = true;
  }
  Figures f;
  double mean = static_cast<double>(voxels.centers.rows()) / K, var = 0;
  for (Eigen::Index c = 0; c < K; ++c) {
    var += (count[c] - mean) * (count[c] - mean) / K;
    if (count[c] > 0)
      f.energy +=
          0.5 * (centers.row(c).cast<double>().transpose() - sum[c] / count[c]).squaredNorm();
    const Eigen::Vector3d g =
        (centers.row(c).cast<double>().transpose() - voxels.spec.origin) / voxels.spec.voxelSize;
    f.outside +=
        !inside.count({static_cast<int>(std::floor(g.x())), static_cast<int>(std::floor(g.y())),
                       static_cast<int>(std::floor(g.z()))});
  }
  f.dfu = std::sqrt(var) / mean;
  return f;
}

TEST(TrackLloyd, CoarsenedVoxelsAreTheirBlocksSums) {
  VoxelSet fine = torusVoxels();
  for (int factor : {2, 4}) {
    // The blocks by brute force: count and coordinate sums per (i, j, k) / factor.
    std::map<std::array<int, 3>, std::array<int64_t, 4>> blocks;
    for (Eigen::Index v = 0; v < fine.coords.rows(); ++v) {
      auto& b = blocks[{fine.coords(v, 0) / factor, fine.coords(v, 1) / factor,
                        fine.coords(v, 2) / factor}];
      b[0] += 1;
      for (int d = 0; d < 3; ++d)
        b[d + 1] += fine.coords(v, d);
    }
    const VoxelSet coarse = coarsenVoxels(fine, factor);
    ASSERT_EQ(coarse.centers.rows(), static_cast<Eigen::Index>(blocks.size()));
    ASSERT_EQ(coarse.weight.size(), blocks.size());
    std::map<std::array<int, 3>, std::array<int64_t, 4>> found;
    for (Eigen::Index v = 0; v < coarse.coords.rows(); ++v) {
      const std::array<int64_t, 4> b{coarse.weight[v], coarse.coords(v, 0), coarse.coords(v, 1),
                                     coarse.coords(v, 2)};
      // Every fine voxel of a block has the block's coordinates, so their mean does too.
      const std::array<int, 3> at{static_cast<int>(b[1] / b[0] / factor),
                                  static_cast<int>(b[2] / b[0] / factor),
                                  static_cast<int>(b[3] / b[0] / factor)};
      EXPECT_TRUE(found.emplace(at, b).second) << "block listed twice";
      for (int d = 0; d < 3; ++d)
        EXPECT_NEAR(coarse.centers(v, d),
                    fine.spec.origin[d] + fine.spec.voxelSize * (double(b[d + 1]) / b[0] + 0.5),
                    1e-5);
    }
    EXPECT_EQ(found, blocks) << "factor " << factor;
    // The order of the fine voxels does not matter (a grid's come sorted along y).
    VoxelSet shuffled = fine;
    std::vector<Eigen::Index> order(static_cast<size_t>(fine.coords.rows()));
    for (size_t v = 0; v < order.size(); ++v)
      order[v] = static_cast<Eigen::Index>(v);
    std::shuffle(order.begin(), order.end(), std::mt19937(5));
    for (size_t v = 0; v < order.size(); ++v) {
      shuffled.coords.row(v) = fine.coords.row(order[v]);
      shuffled.centers.row(v) = fine.centers.row(order[v]);
    }
    const VoxelSet again = coarsenVoxels(shuffled, factor);
    EXPECT_EQ(again.coords, coarse.coords);
    EXPECT_EQ(again.weight, coarse.weight);
  }
}

TEST(TrackLloyd, WeightedAssignmentGivesTheCellsOfTheBlocks) {
  const VoxelSet fine = torusVoxels();
  const VoxelSet coarse = coarsenVoxels(fine, 2);
  std::mt19937 rng(3);
  std::uniform_int_distribution<Eigen::Index> pick(0, fine.centers.rows() - 1);
  Points centers(40, 3);
  for (Eigen::Index c = 0; c < centers.rows(); ++c)
    centers.row(c) = fine.centers.row(pick(rng));
  IncrementalAssignment assignment(coarse);
  std::normal_distribution<float> jitter(0, 0.3f * static_cast<float>(fine.spec.voxelSize));
  for (int step = 0; step < 3; ++step) {
    assignment.update(centers);
    const auto moments = assignment.cellMeans();
    // Each block counts its fine voxels into the cell of its mean position.
    std::vector<int64_t> count(static_cast<size_t>(centers.rows()), 0);
    std::vector<Eigen::Vector3d> sum(count.size(), Eigen::Vector3d::Zero());
    for (Eigen::Index v = 0; v < coarse.centers.rows(); ++v) {
      const int32_t c = nearestCenter(coarse.centers.row(v).data(), centers);
      count[c] += coarse.weight[v];
      sum[c] += coarse.coords.row(v).cast<double>().transpose();
    }
    for (Eigen::Index c = 0; c < centers.rows(); ++c) {
      ASSERT_EQ(moments[c].count, count[c]) << "step " << step << ", cell " << c;
      if (count[c] == 0) continue;
      const Eigen::Vector3d mean =
          fine.spec.origin +
          fine.spec.voxelSize * (sum[c] / double(count[c]) + Eigen::Vector3d::Constant(0.5));
      EXPECT_LT((moments[c].mean - mean).norm(), 1e-9);
    }
    for (Eigen::Index c = 0; c < centers.rows(); ++c)
      for (int d = 0; d < 3; ++d)
        centers(c, d) += jitter(rng);
  }
}

TEST(TrackLloyd, MultilevelConvergesToACentroidalTessellation) {
  // 2000 voxels per cell: the sampler runs on a 2× coarser set first.
  const VoxelSet voxels = boxVoxels(40, 40, 40);
  LloydOptions options;
  options.method = LloydMethod::Multilevel;
  options.centers = 32;
  const LloydResult result = lloydSample(voxels, options);
  EXPECT_GT(result.coarseIterations, 0);
  EXPECT_LT(result.iterations, options.iterations);
  EXPECT_LT(result.lastMove, options.tolerance);
  EXPECT_LT(largestCentroidOffset(voxels, result.centers), 0.002);  // voxels
}

TEST(TrackLloyd, MultilevelIsNoLessUniformThanPlainLloyd) {
  // A non-convex volume with ~1200 voxels per cell.
  const VoxelSet voxels = torusVoxels(80);
  LloydOptions options;
  options.method = LloydMethod::Multilevel;
  options.centers = 60;
  const LloydResult multi = lloydSample(voxels, options);
  options.method = LloydMethod::Plain;
  const LloydResult plain = lloydSample(voxels, options);
  EXPECT_GT(multi.coarseIterations, 0);
  EXPECT_EQ(plain.coarseIterations, 0);
  const Figures m = figuresOf(voxels, multi.centers), p = figuresOf(voxels, plain.centers);
  EXPECT_EQ(m.outside, 0);
  EXPECT_EQ(p.outside, 0);
  // Where a sampling settles depends on its path; a broken one is far less uniform.
  EXPECT_LT(m.dfu, 1.1 * p.dfu + 0.005) << "plain " << p.dfu;
  EXPECT_LE(m.energy, p.energy);
  EXPECT_NEAR(multi.uniformityEnergy, m.energy, 1e-6 * p.energy + 1e-12);
}

TEST(TrackLloyd, MultilevelIsTheSameOnAnyThreadCount) {
  const VoxelSet voxels = torusVoxels(80);
  LloydOptions options;
  options.method = LloydMethod::Multilevel;
  options.centers = 60;
  options.seed = 4;
  options.iterations = 40;  // per level: enough for scheduling to matter
  const LloydResult all = lloydSample(voxels, options);
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  const LloydResult single = lloydSample(voxels, options);
  EXPECT_GT(all.coarseIterations, 0);
  EXPECT_EQ(all.centers, single.centers);
  EXPECT_EQ(all.cell, single.cell);
  EXPECT_EQ(all.iterations, single.iterations);
}

TEST(TrackLloyd, SettingsWithoutAMethodSamplePlainly) {
  // tracking.json files written before the option must resume exactly as they ran.
  TrackingSettings settings;
  settings.sampling.method = LloydMethod::Multilevel;
  nlohmann::json json = toJson(settings);
  EXPECT_EQ(json["sampling"]["method"], "multilevel");
  EXPECT_EQ(trackingSettingsFromJson(json).sampling.method, LloydMethod::Multilevel);
  json["sampling"]["method"] = "plain";
  EXPECT_EQ(trackingSettingsFromJson(json).sampling.method, LloydMethod::Plain);
  json["sampling"].erase("method");
  EXPECT_EQ(trackingSettingsFromJson(json).sampling.method, LloydMethod::Plain);
  json["sampling"]["method"] = "lbfgs";
  EXPECT_THROW(trackingSettingsFromJson(json), Error);
}

TEST(TrackLloyd, OneNamePerMethod) {
  test::expectEnumNames(lloydMethodNames(), "sampling method",
                        {{LloydMethod::Plain, "plain"}, {LloydMethod::Multilevel, "multilevel"}});
}

// tracking.json's affinity filter is read by its name: another name is an error, not Iir.
TEST(TrackLloyd, AffinityFilterNamesAndAnUnknownOneInTrackingJson) {
  test::expectEnumNames(affinityFilterNames(), "affinity filter",
                        {{AffinityFilter::Iir, "iir"}, {AffinityFilter::Min, "min"}});
  TrackingSettings settings;
  settings.filter = AffinityFilter::Min;
  nlohmann::json json = toJson(settings);
  EXPECT_EQ(json["tracking"]["filter"], "min");
  EXPECT_EQ(trackingSettingsFromJson(json).filter, AffinityFilter::Min);
  json["tracking"]["filter"] = "median";
  EXPECT_THROW(trackingSettingsFromJson(json), Error);
}

TEST(TrackLloyd, TooFewVoxelsIsAnError) {
  const VoxelSet voxels = torusVoxels();
  LloydOptions options;
  options.centers = static_cast<int>(voxels.centers.rows()) + 1;
  EXPECT_THROW(lloydSample(voxels, options), Error);
}

}  // namespace
}  // namespace tvm
