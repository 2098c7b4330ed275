#include "pipeline/track/lloyd_sampling.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <unordered_set>

#include "pipeline/model/error.h"
#include "pipeline/track/coarse_voxels.h"

namespace tvm {
namespace {

// The voxel of `p` is inside when one of the set's voxels has its integer coordinates; a
// sorted key list answers that without the grid.
int64_t key(int64_t i, int64_t j, int64_t k) {
  return (k * (1 << 21) + j) * (1 << 21) + i;
}

// One voxel set (a grid's, or a coarsened one, which must outlive this) and the nearest
// centers of its voxels, kept up to date from step to step.
class LloydLevel {
 public:
  explicit LloydLevel(const VoxelSet& voxels) : voxels_(voxels), assignment_(voxels) {}

  // c ← c + ω (x̄ + offset − c) for every center (x̄ its cell's centroid); a center that lost
  // every voxel (over-relaxation can throw one out) restarts at a random voxel, drawn from the
  // seeded stream. Returns the largest move (infinite after a restart).
  double step(Points& centers, double omega, std::mt19937_64& rng,
              const std::vector<Eigen::Vector3d>* offset = nullptr) {
    const Eigen::Index n = voxels_.centers.rows();
    assignment_.update(centers);
    const auto moments = assignment_.cellMeans();
    double moved = 0;
    for (Eigen::Index c = 0; c < centers.rows(); ++c) {
      if (moments[c].count == 0) {
        std::uniform_int_distribution<Eigen::Index> pick(0, n - 1);
        centers.row(c) = voxels_.centers.row(pick(rng));
        moved = INFINITY;
        continue;
      }
      const Eigen::Vector3d c0 = centers.row(c).cast<double>().transpose();
      const Eigen::Vector3d target = offset ? moments[c].mean + (*offset)[c] : moments[c].mean;
      const Eigen::Vector3d c1 = c0 + omega * (target - c0);
      moved = std::max(moved, (c1 - c0).norm());
      centers.row(c) = c1.cast<float>().transpose();
    }
    return moved;
  }

  // Every cell's centroid at `centers` (an empty cell's center where it is).
  std::vector<Eigen::Vector3d> centroids(const Points& centers) {
    assignment_.update(centers);
    const auto moments = assignment_.cellMeans();
    std::vector<Eigen::Vector3d> x(moments.size());
    for (size_t c = 0; c < x.size(); ++c)
      x[c] = moments[c].count > 0 ? moments[c].mean
                                  : Eigen::Vector3d(centers.row(c).cast<double>().transpose());
    return x;
  }

 private:
  const VoxelSet& voxels_;
  IncrementalAssignment assignment_;
};

// Lloyd steps until no center moves more than `tolerance` (world units) or `steps` ran;
// progress from `from` to `to`. The last step is a plain one (ω = 1) unless `plainLast` is
// false. With `settle`, so is one more step after the tolerance is met: it puts every center
// on its cell's centroid, where an over-relaxed step leaves it (ω − 1) × its last move beyond.
struct LevelRun {
  int steps = 0;
  double lastMove = 0;
  bool converged = false;
};
struct RelaxOptions {
  int steps = 0;
  double overRelaxation = 1;
  double tolerance = 0;
  bool settle = false, plainLast = true;
  const std::vector<Eigen::Vector3d>* offset = nullptr;
};
LevelRun relax(LloydLevel& level, Points& centers, const RelaxOptions& o, std::mt19937_64& rng,
               const Progress& progress, double from, double to) {
  LevelRun run;
  bool settling = false;
  for (int step = 0; step < o.steps || settling; ++step) {
    report(progress, from + (to - from) * std::min(step, o.steps) / o.steps, "sampling");
    const bool last = (o.plainLast && step + 1 == o.steps) || settling;
    const double moved = level.step(centers, last ? 1.0 : o.overRelaxation, rng, o.offset);
    run.steps = step + 1;
    run.lastMove = moved;
    if (settling) {
      run.converged = true;
      break;
    }
    if (o.tolerance > 0 && moved < o.tolerance) {
      run.converged = true;
      if (!o.settle || last || o.overRelaxation == 1.0) break;
      run.converged = false;
      settling = true;
    }
    if (step + 1 == o.steps && !settling) break;
  }
  return run;
}

// Full approximation cycles: over-relaxed steps on the full set per cycle, and cycles before
// the full set is relaxed to the tolerance alone (on gears 256/1000, 4 cycles: 118 full-set
// steps instead of 188 without them, and a lower CVT energy).
constexpr int kSmoothingSteps = 3;
constexpr int kCycles = 4;

// Coarsest level first: 4× or 2× coarser while a cell keeps enough coarse voxels that the
// coarse cells' shapes are those of the fine cells.
std::vector<int> levelFactors(Eigen::Index voxels, int centers) {
  constexpr double kMinCoarseVoxelsPerCell = 64;
  std::vector<int> factors;
  for (int f : {4, 2})
    if (static_cast<double>(voxels) / (f * f * f) >= kMinCoarseVoxelsPerCell * centers)
      factors.push_back(f);
  factors.push_back(1);
  return factors;
}

// Coarse-to-fine, then two-level cycles of the full approximation scheme: a few over-relaxed
// steps on the full set, the difference d between its cells' centroids and the coarse set's
// at the same centers, and a coarse solve of c = x̄_coarse(c) + d. The coarse set's error
// (its boundary blocks go to one cell whole) is what d cancels, so the corrected coarse fixed
// point is the full set's up to how d changes on the way; without it the full set starts
// 0.15 voxel RMS off its fixed point and takes as many steps as from random seeds.
void multilevel(const VoxelSet& voxels, const RelaxOptions& fineOptions, std::mt19937_64& rng,
                const Progress& progress, LloydResult& result) {
  const Eigen::Index n = voxels.centers.rows();
  const int K = static_cast<int>(result.centers.rows());
  const double a = voxels.spec.voxelSize;
  const std::vector<int> factors = levelFactors(n, K);
  std::vector<VoxelSet> sets;
  std::vector<std::unique_ptr<LloydLevel>> levels;
  for (int f : factors)
    if (f > 1) sets.push_back(coarsenVoxels(voxels, f));
  for (const VoxelSet& set : sets)
    levels.push_back(std::make_unique<LloydLevel>(set));
  LloydLevel fine(voxels);
  const double share = 1.0 / (levels.size() + 1);
  for (size_t l = 0; l < levels.size(); ++l) {
    RelaxOptions o = fineOptions;
    o.tolerance *= factors[l];
    result.coarseIterations +=
        relax(*levels[l], result.centers, o, rng, progress, l * share, (l + 1) * share).steps;
  }
  LevelRun run;
  if (!levels.empty()) {
    LloydLevel& coarse = *levels.back();
    RelaxOptions smooth = fineOptions, solve = fineOptions;
    smooth.steps = kSmoothingSteps, smooth.settle = true, smooth.plainLast = false;
    solve.tolerance *= factors[levels.size() - 1];
    for (int cycle = 0; cycle < kCycles && !run.converged; ++cycle) {
      run = relax(fine, result.centers, smooth, rng, {}, 0, 1);
      result.iterations += run.steps;
      if (run.converged) break;
      const auto fineX = fine.centroids(result.centers), coarseX = coarse.centroids(result.centers);
      ++result.iterations, ++result.coarseIterations;
      std::vector<Eigen::Vector3d> d(static_cast<size_t>(K));
      for (int c = 0; c < K; ++c)
        d[c] = fineX[c] - coarseX[c];
      solve.offset = &d;
      result.coarseIterations += relax(coarse, result.centers, solve, rng, {}, 0, 1).steps;
    }
  }
  if (!run.converged) {
    RelaxOptions o = fineOptions;
    o.settle = true;
    run = relax(fine, result.centers, o, rng, progress, levels.size() * share, 1);
    result.iterations += run.steps;
  }
  result.lastMove = run.lastMove / a;
}

}  // namespace

const EnumNames<LloydMethod>& lloydMethodNames() {
  static constexpr EnumName<LloydMethod> kNames[] = {{LloydMethod::Plain, "plain"},
                                                     {LloydMethod::Multilevel, "multilevel"}};
  static constexpr EnumNames<LloydMethod> kTable{"sampling method", kNames, {}};
  return kTable;
}

std::string_view toString(LloydMethod method) {
  return lloydMethodNames().name(method);
}

LloydMethod lloydMethodFromString(std::string_view name) {
  return lloydMethodNames().parse(name);
}

LloydResult lloydSample(const VoxelSet& voxels, const LloydOptions& options,
                        const Progress& progress) {
  const Eigen::Index n = voxels.centers.rows();
  const int K = options.centers;
  if (K <= 0) throw Error("sampling: the center count must be positive");
  if (n < K)
    throw Error("sampling: " + std::to_string(K) +
                " centers need at least as many inside voxels, " + "the first frame has " +
                std::to_string(n) + " (use a finer grid)");
  std::mt19937_64 rng(options.seed);
  // K distinct random voxels (partial Fisher–Yates over the indices).
  std::vector<int64_t> order(static_cast<size_t>(n));
  for (Eigen::Index v = 0; v < n; ++v)
    order[v] = v;
  LloydResult result;
  result.centers.resize(K, 3);
  for (int c = 0; c < K; ++c) {
    std::uniform_int_distribution<int64_t> pick(c, n - 1);
    std::swap(order[c], order[pick(rng)]);
    result.centers.row(c) = voxels.centers.row(order[c]);
  }

  const double a = voxels.spec.voxelSize;
  RelaxOptions relaxOptions;
  relaxOptions.steps = options.iterations;
  relaxOptions.overRelaxation = options.overRelaxation;
  relaxOptions.tolerance = options.tolerance * a;
  if (options.method == LloydMethod::Plain) {
    LloydLevel level(voxels);
    const LevelRun run = relax(level, result.centers, relaxOptions, rng, progress, 0, 1);
    result.iterations = run.steps;
    result.lastMove = run.lastMove / a;
  } else {
    multilevel(voxels, relaxOptions, rng, progress, result);
  }

  // Final cells and energy; a centroid can fall outside a non-convex volume, so such a center
  // is moved to the voxel of its own cell nearest to it.
  result.cell = assignToNearest(voxels.centers, result.centers);
  const auto moments = cellMoments(voxels, result.cell, K, false);
  std::unordered_set<int64_t> inside;
  inside.reserve(static_cast<size_t>(n));
  for (Eigen::Index v = 0; v < n; ++v)
    inside.insert(key(voxels.coords(v, 0), voxels.coords(v, 1), voxels.coords(v, 2)));
  std::vector<int> outside;
  for (int c = 0; c < K; ++c) {
    const Eigen::Vector3d g =
        ((result.centers.row(c).cast<double>().transpose() - voxels.spec.origin) / a);
    const int64_t i = static_cast<int64_t>(std::floor(g.x())),
                  j = static_cast<int64_t>(std::floor(g.y())),
                  k = static_cast<int64_t>(std::floor(g.z()));
    if (i < 0 || j < 0 || k < 0 || !inside.count(key(i, j, k))) outside.push_back(c);
  }
  if (!outside.empty()) {
    std::vector<float> best(static_cast<size_t>(K), INFINITY);
    std::vector<Eigen::Index> bestVoxel(static_cast<size_t>(K), -1);
    for (Eigen::Index v = 0; v < n; ++v) {
      const int c = result.cell[v];
      const float d = (voxels.centers.row(v) - result.centers.row(c)).squaredNorm();
      if (d < best[c]) best[c] = d, bestVoxel[c] = v;
    }
    for (int c : outside)
      if (bestVoxel[c] >= 0) result.centers.row(c) = voxels.centers.row(bestVoxel[c]);
    result.cell = assignToNearest(voxels.centers, result.centers);
  }
  result.uniformityEnergy = 0;
  for (int c = 0; c < K; ++c)
    if (moments[c].count > 0)
      result.uniformityEnergy +=
          0.5 * (result.centers.row(c).cast<double>().transpose() - moments[c].mean).squaredNorm();
  report(progress, 1.0, "sampling");
  return result;
}

}  // namespace tvm
