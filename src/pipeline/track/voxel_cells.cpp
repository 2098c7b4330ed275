#include "pipeline/track/voxel_cells.h"

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cassert>
#include <cmath>

#include "pipeline/geometry/point_index.h"

namespace tvm {

VoxelSet voxelSetOf(const VoxelGrid& grid) {
  VoxelSet set;
  set.spec = grid.spec();
  set.coords = grid.occupiedVoxels();
  set.centers = grid.occupiedCenters();
  return set;
}

std::vector<int32_t> assignToNearest(const Points& voxelCenters, const Points& centers) {
  std::vector<int32_t> cell(static_cast<size_t>(voxelCenters.rows()), -1);
  if (centers.rows() == 0) return cell;
  const PointIndex index(centers);
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, voxelCenters.rows(), 4096),
                    [&](const tbb::blocked_range<Eigen::Index>& range) {
                      int32_t nearest;
                      float d2;
                      for (Eigen::Index v = range.begin(); v < range.end(); ++v) {
                        index.nearest(voxelCenters.row(v).data(), 1, &nearest, &d2);
                        cell[v] = nearest;
                      }
                    });
  return cell;
}

namespace {

constexpr int kNeighbours = 24;  // enough for 2·|v − c| around a Lloyd-regular cell

// Every center's nearest other centers, nearest first, with their distances and
// coordinates laid out for a vectorised scan.
struct NeighbourLists {
  int count = 0;  // per center (≤ kNeighbours)
  std::vector<int32_t> id;
  std::vector<float> distance, x, y, z;

  NeighbourLists(const Points& centers, const PointIndex& index) {
    const Eigen::Index K = centers.rows();
    count = static_cast<int>(std::min<Eigen::Index>(kNeighbours, K - 1));
    const size_t n = static_cast<size_t>(K) * kNeighbours;
    id.assign(n, -1);
    distance.assign(n, INFINITY);
    x.assign(n, 0), y.assign(n, 0), z.assign(n, 0);
    if (count <= 0) return;
    tbb::parallel_for(Eigen::Index{0}, K, [&](Eigen::Index c) {
      int32_t ids[kNeighbours + 1];
      float d2[kNeighbours + 1];
      const int found = index.nearest(centers.row(c).data(), count + 1, ids, d2);
      int row = 0;
      for (int m = 0; m < found && row < count; ++m) {
        if (ids[m] == c) continue;
        const size_t at = static_cast<size_t>(c) * kNeighbours + row++;
        id[at] = ids[m];
        distance[at] = std::sqrt(d2[m]);
        x[at] = centers(ids[m], 0), y[at] = centers(ids[m], 1), z[at] = centers(ids[m], 2);
      }
    });
  }
};

float squaredDistance(const float* v, const float* c) {
  const float dx = v[0] - c[0], dy = v[1] - c[1], dz = v[2] - c[2];
  return dx * dx + dy * dy + dz * dz;
}

struct Nearest {
  int32_t cell;
  float upper, lower;
};

// The nearest center of v (smallest squared distance, then index) and the distance bounds,
// searching around `hint`: every center nearer than the hint lies within 2·|v − hint| of it.
Nearest searchAround(const float* v, int32_t hint, const Points& centers,
                     const NeighbourLists& lists, const PointIndex& index) {
  const float hint2 = squaredDistance(v, centers.row(hint).data());
  const float reach = 2.0f * std::sqrt(hint2) * (1 + 1e-5f) + 1e-7f;
  const size_t row = static_cast<size_t>(hint) * kNeighbours;
  const float* distance = &lists.distance[row];
  int scanned = 0;
  while (scanned < lists.count && distance[scanned] <= reach)
    ++scanned;
  const bool complete = scanned < lists.count || lists.count + 1 == centers.rows();
  if (!complete) {
    // The list is too short for this voxel: the k-d tree, then the same (distance, index)
    // order over what it found.
    constexpr int kFound = 4;
    int32_t ids[kFound];
    float found2[kFound];
    const int found = index.nearest(v, kFound, ids, found2);
    int32_t best = -1;
    float bestD2 = INFINITY, secondD2 = INFINITY;
    for (int m = 0; m < found; ++m) {
      const float d2 = squaredDistance(v, centers.row(ids[m]).data());
      if (d2 < bestD2 || (d2 == bestD2 && ids[m] < best)) {
        secondD2 = bestD2;
        best = ids[m], bestD2 = d2;
      } else if (d2 < secondD2) {
        secondD2 = d2;
      }
    }
    // Beyond the last one found, every center is at least as far as it.
    if (found == kFound) secondD2 = std::min(secondD2, found2[kFound - 1]);
    return {best, std::sqrt(bestD2) * (1 + 1e-6f), std::sqrt(secondD2) * (1 - 1e-5f)};
  }
  float d2[kNeighbours];
  const float *x = &lists.x[row], *y = &lists.y[row], *z = &lists.z[row];
  for (int m = 0; m < scanned; ++m) {
    const float dx = v[0] - x[m], dy = v[1] - y[m], dz = v[2] - z[m];
    d2[m] = dx * dx + dy * dy + dz * dz;
  }
  int32_t best = hint;
  float bestD2 = hint2, secondD2 = INFINITY;
  const int32_t* id = &lists.id[row];
  for (int m = 0; m < scanned; ++m) {
    if (d2[m] < bestD2 || (d2[m] == bestD2 && id[m] < best)) {
      secondD2 = bestD2;
      best = id[m], bestD2 = d2[m];
    } else if (d2[m] < secondD2) {
      secondD2 = d2[m];
    }
  }
  // Centers beyond the scanned ones are at least (their distance to the hint − |v − hint|)
  // away from v.
  float lower = std::sqrt(secondD2);
  if (scanned < lists.count) lower = std::min(lower, distance[scanned] - std::sqrt(hint2));
  return {best, std::sqrt(bestD2) * (1 + 1e-6f), lower * (1 - 1e-6f) - 1e-7f};
}

}  // namespace

IncrementalAssignment::IncrementalAssignment(const VoxelSet& voxels)
    : voxels_(&voxels),
      cell_(static_cast<size_t>(voxels.centers.rows()), -1),
      upper_(cell_.size(), 0.0f),
      lower_(cell_.size(), -1.0f) {}

// One update's view of the centers: how far each moved since the last call, and the bounds
// those moves loosen. Its steps run per run of voxels, in parallel.
struct IncrementalAssignment::Pass {
  struct Change {
    int64_t voxel;
    int32_t from, to;
  };
  // What one thread's share of the runs collects.
  struct Share {
    std::vector<Change>& changed;
    int64_t queried = 0;
    int32_t hint = -1;  // the previous voxel's center: neighbours share theirs mostly
  };

  IncrementalAssignment& a;
  const Points& centers;
  const std::vector<float>& moved;  // per center, rounded up; all infinite when stale
  float maxMove;
  const PointIndex index;
  const NeighbourLists lists;
  // A voxel of cell c can only get nearer to c's listed neighbours than its lower bound says
  // by their largest move; every other center is at least (c's farthest listed neighbour −
  // the voxel's distance to c) away. Much tighter than the largest move of all centers.
  std::vector<float> nearMove, reach;

  Pass(IncrementalAssignment& assignment, const Points& c, const std::vector<float>& m, float max)
      : a(assignment), centers(c), moved(m), maxMove(max), index(c), lists(c, index) {
    const Eigen::Index K = centers.rows();
    nearMove.assign(static_cast<size_t>(K), 0.0f);
    reach.resize(static_cast<size_t>(K));
    if (!std::isfinite(maxMove)) return;
    for (Eigen::Index k = 0; k < K; ++k) {
      const size_t row = static_cast<size_t>(k) * kNeighbours;
      for (int n = 0; n < lists.count; ++n)
        nearMove[k] = std::max(nearMove[k], moved[lists.id[row + n]]);
      reach[k] = lists.count + 1 == K || lists.count == 0
                     ? INFINITY
                     : lists.distance[row + lists.count - 1] * (1 - 1e-6f);
    }
  }

  // A run whose voxels all stay in its one cell by the run's bounds is stepped whole (true);
  // otherwise its voxels get their own bounds as of the last step back.
  bool stepRunWhole(Run& run, Eigen::Index first, Eigen::Index last, Share& share) const {
    if (run.cell < 0) return false;
    // The same step as for one voxel (stepVoxel), on the run's bounds.
    const int32_t c = run.cell;
    const float upper = run.upper + moved[c];
    const float lower = std::min(run.lower - nearMove[c], reach[c] - upper);
    if (upper < lower) {
      run.upper = upper, run.lower = lower;
      run.moved += moved[c], run.maxMoved += maxMove;
      share.hint = c;
      return true;
    }
    // Each voxel's bounds as of the last step: its upper bound grew by the center's moves;
    // its lower bound is the run's, or its own less the largest moves.
    for (Eigen::Index v = first; v < last; ++v) {
      a.upper_[v] += run.moved;
      a.lower_[v] = std::max(run.lower, a.lower_[v] - run.maxMoved);
    }
    return false;
  }

  // Voxel v's bounds after the moves; its nearest center searched for when they cross.
  void stepVoxel(Eigen::Index v, Share& share) const {
    const float* p = a.voxels_->centers.row(v).data();
    const int32_t c = a.cell_[v];
    float& upper = a.upper_[v];
    float& lower = a.lower_[v];
    if (c >= 0 && std::isfinite(maxMove)) {
      const float decayed = lower - nearMove[c];
      upper += moved[c];
      lower = std::min(decayed, reach[c] - upper);
      if (upper < lower) return;
      upper = std::sqrt(squaredDistance(p, centers.row(c).data())) * (1 + 1e-6f);
      lower = std::min(decayed, reach[c] - upper);
      if (upper < lower) return;
    }
    int32_t start = c >= 0 ? c : share.hint;
    if (start < 0) {
      float d2;
      index.nearest(p, 1, &start, &d2);
    }
    const Nearest n = searchAround(p, start, centers, lists, index);
    upper = n.upper;
    lower = n.lower;
    share.hint = n.cell;
    if (n.cell != c) {
      share.changed.push_back({v, c, n.cell});
      a.cell_[v] = n.cell;
    }
    ++share.queried;
  }

  void stepRun(Eigen::Index r, Share& share) const {
    Run& run = a.runs_[r];
    const Eigen::Index voxelCount = a.voxels_->centers.rows();
    const Eigen::Index first = r * kRun, last = std::min(first + kRun, voxelCount);
    if (stepRunWhole(run, first, last, share)) return;
    for (Eigen::Index v = first; v < last; ++v)
      stepVoxel(v, share);
    // One cell for the whole run: its bounds from now on.
    run = Run{};
    run.cell = a.cell_[first];
    run.lower = INFINITY;
    for (Eigen::Index v = first; v < last && run.cell >= 0; ++v) {
      if (a.cell_[v] != run.cell) run.cell = -1;
      run.lower = std::min(run.lower, a.lower_[v]);
      run.upper = std::max(run.upper, a.upper_[v]);
    }
  }

  // The cells' counts and coordinate sums follow the voxels that changed cell.
  void addChanges(const std::vector<Change>& changed) const {
    const std::vector<int32_t>& weight = a.voxels_->weight;
    const VoxelCoords& coords = a.voxels_->coords;
    for (const Change& change : changed) {
      const int64_t w = weight.empty() ? 1 : weight[change.voxel];
      const int64_t i = coords(change.voxel, 0), j = coords(change.voxel, 1),
                    k = coords(change.voxel, 2);
      if (change.from >= 0) {
        auto& s = a.sums_[change.from];
        s[0] -= w, s[1] -= i, s[2] -= j, s[3] -= k;
      }
      auto& s = a.sums_[change.to];
      s[0] += w, s[1] += i, s[2] += j, s[3] += k;
    }
  }
};

const std::vector<int32_t>& IncrementalAssignment::update(const Points& centers) {
  const Eigen::Index K = centers.rows();
  // How far each center moved since the last call; everything is stale on a count change.
  std::vector<float> moved(static_cast<size_t>(K), INFINITY);
  float maxMove = INFINITY;
  if (previous_.rows() == K) {
    maxMove = 0;
    for (Eigen::Index c = 0; c < K; ++c) {
      // Rounded up a little so float bounds stay bounds.
      moved[c] = (centers.row(c) - previous_.row(c)).norm() * (1 + 1e-5f) + 1e-7f;
      maxMove = std::max(maxMove, moved[c]);
    }
  } else {
    std::fill(cell_.begin(), cell_.end(), -1);
    sums_.assign(static_cast<size_t>(K), {0, 0, 0, 0});
  }
  previous_ = centers;
  lastQueried_ = 0;
  if (K == 0) return cell_;
  const Pass pass(*this, centers, moved, maxMove);
  const Eigen::Index runCount = (voxels_->centers.rows() + kRun - 1) / kRun;
  if (!std::isfinite(maxMove)) runs_.assign(static_cast<size_t>(runCount), Run{});
  tbb::enumerable_thread_specific<std::vector<Pass::Change>> changes;
  std::atomic<int64_t> queried{0};
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, runCount, 256),
                    [&](const tbb::blocked_range<Eigen::Index>& range) {
                      Pass::Share share{changes.local()};
                      for (Eigen::Index r = range.begin(); r < range.end(); ++r)
                        pass.stepRun(r, share);
                      queried += share.queried;
                    });
  lastQueried_ = queried;
  for (const auto& changed : changes)
    pass.addChanges(changed);
  return cell_;
}

std::vector<CellMoments> IncrementalAssignment::cellMeans() const {
  std::vector<CellMoments> moments(sums_.size());
  const double a = voxels_->spec.voxelSize;
  const Eigen::Vector3d shift = voxels_->spec.origin + Eigen::Vector3d::Constant(0.5 * a);
  for (size_t c = 0; c < sums_.size(); ++c) {
    const auto& s = sums_[c];
    moments[c].count = s[0];
    if (s[0] == 0) continue;
    const double n = static_cast<double>(s[0]);
    moments[c].mean = shift + a * Eigen::Vector3d(s[1] / n, s[2] / n, s[3] / n);
  }
  return moments;
}

std::vector<CellMoments> cellMoments(const VoxelSet& voxels, const std::vector<int32_t>& cell,
                                     int cellCount, bool withSecond) {
  assert(voxels.weight.empty() || !withSecond);
  // Integer sums of coordinates (9 numbers: 3 first, 6 second) per cell.
  using Sums = std::vector<std::array<int64_t, 10>>;
  tbb::combinable<Sums> partial([&] { return Sums(static_cast<size_t>(cellCount)); });
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, voxels.coords.rows(), 8192),
                    [&](const tbb::blocked_range<Eigen::Index>& range) {
                      Sums& sums = partial.local();
                      for (Eigen::Index v = range.begin(); v < range.end(); ++v) {
                        const int32_t c = cell[v];
                        if (c < 0) continue;
                        const int64_t x = voxels.coords(v, 0), y = voxels.coords(v, 1),
                                      z = voxels.coords(v, 2);
                        auto& s = sums[c];
                        s[0] += voxels.weight.empty() ? 1 : voxels.weight[v];
                        s[1] += x, s[2] += y, s[3] += z;
                        if (withSecond) {
                          s[4] += x * x, s[5] += y * y, s[6] += z * z;
                          s[7] += x * y, s[8] += x * z, s[9] += y * z;
                        }
                      }
                    });
  Sums total(static_cast<size_t>(cellCount));
  partial.combine_each([&](const Sums& sums) {
    for (size_t c = 0; c < total.size(); ++c)
      for (int k = 0; k < 10; ++k)
        total[c][k] += sums[c][k];
  });
  std::vector<CellMoments> moments(static_cast<size_t>(cellCount));
  const double a = voxels.spec.voxelSize;
  // World position v = o + a (g + ½) for integer coordinates g.
  const Eigen::Vector3d shift = voxels.spec.origin + Eigen::Vector3d::Constant(0.5 * a);
  for (size_t c = 0; c < total.size(); ++c) {
    const auto& s = total[c];
    CellMoments& m = moments[c];
    m.count = s[0];
    if (m.count == 0) continue;
    const double n = static_cast<double>(s[0]);
    const Eigen::Vector3d g(s[1] / n, s[2] / n, s[3] / n);
    m.mean = shift + a * g;
    if (withSecond) {
      Eigen::Matrix3d gg;
      gg << s[4] / n, s[7] / n, s[8] / n, s[7] / n, s[5] / n, s[9] / n, s[8] / n, s[9] / n,
          s[6] / n;
      // E[(s + a g)(s + a g)ᵀ] = s sᵀ + a (s E[g]ᵀ + E[g] sᵀ) + a² E[g gᵀ].
      m.second = shift * shift.transpose() + a * (shift * g.transpose() + g * shift.transpose()) +
                 a * a * gg;
    }
  }
  return moments;
}

}  // namespace tvm
