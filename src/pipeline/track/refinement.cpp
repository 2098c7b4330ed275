#include "pipeline/track/refinement.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numeric>
#include <string>

#include "pipeline/geometry/kabsch.h"
#include "pipeline/geometry/trajectory_metrics.h"
#include "pipeline/model/error.h"
#include "pipeline/track/affinity_graph.h"
#include "pipeline/track/voxel_cells.h"

namespace tvm {

nlohmann::json toJson(const RefinementResult& r) {
  return {{"centers_kept", r.kept.size()},
          {"dropped", r.dropped},
          {"sweeps", r.sweeps},
          {"last_move", r.lastMove},
          {"energy_before", r.energyBefore},
          {"energy_after", r.energyAfter},
          {"seconds", r.seconds}};
}

namespace {

// Fixed neighbourhoods for the whole sequence: frame-0 proximity times how little the pair's
// distance ever changes (the "maximum over frames" form of the motion affinity).
struct Neighbourhoods {
  std::vector<int> start, index;
  std::vector<float> weight;
  std::span<const int> rows(int i) const {
    return {index.data() + start[i], static_cast<size_t>(start[i + 1] - start[i])};
  }
  std::span<const float> weights(int i) const {
    return {weight.data() + start[i], static_cast<size_t>(start[i + 1] - start[i])};
  }
};

Neighbourhoods neighbourhoodsOf(const std::vector<Points>& c, double spacing,
                                const TrackingSettings& s) {
  const int K = static_cast<int>(c[0].rows());
  const double rhoP = s.proximityFalloff * spacing, rhoM = s.motionFalloff * spacing;
  const double sigmaP = -std::log(0.5) / (rhoP * rhoP), sigmaM = -std::log(0.01) / (rhoM * rhoM);
  const double r2 = std::log(1.0 / s.mu) / sigmaP;
  std::vector<std::vector<std::pair<int, float>>> lists(static_cast<size_t>(K));
  tbb::parallel_for(0, K, [&](int i) {
    lists[i].push_back({i, 1.0f});
    for (int j = 0; j < K; ++j) {
      if (j == i) continue;
      const double d0 = (c[0].row(i) - c[0].row(j)).cast<double>().squaredNorm();
      if (d0 > r2) continue;
      double deviation = 0;
      for (const Points& frame : c)
        deviation =
            std::max(deviation,
                     std::abs((frame.row(i) - frame.row(j)).cast<double>().norm() - std::sqrt(d0)));
      const double w = std::exp(-sigmaP * d0 - sigmaM * deviation * deviation);
      if (w >= s.mu) lists[i].push_back({j, static_cast<float>(w)});
    }
  });
  Neighbourhoods n;
  n.start.push_back(0);
  for (const auto& list : lists) {
    for (const auto& [j, w] : list) {
      n.index.push_back(j);
      n.weight.push_back(w);
    }
    n.start.push_back(static_cast<int>(n.index.size()));
  }
  return n;
}

// Input indices to drop: irregular centers, closest pairs first, one of each pair.
std::vector<int> irregularCenters(const std::vector<Points>& c, const RefinementOptions& o) {
  const std::vector<double> d = nearestTrajectoryDistances(c);
  if (d.empty()) return {};
  const std::vector<int> partner = nearestTrajectories(c);
  std::vector<double> sorted = d;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2),
                   sorted.end());
  const double threshold = o.dropBelow * sorted[sorted.size() / 2];
  std::vector<int> order(d.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return d[a] < d[b]; });
  const size_t cap = static_cast<size_t>(o.maxDropFraction * static_cast<double>(d.size()));
  std::vector<char> gone(d.size(), 0);
  std::vector<int> dropped;
  for (int i : order) {
    if (d[i] >= threshold || dropped.size() >= cap) break;
    if (gone[partner[i]]) continue;  // its partner already went: no longer clumped
    gone[i] = 1;
    dropped.push_back(i);
  }
  std::sort(dropped.begin(), dropped.end());
  return dropped;
}

struct SweepResult {
  double energy = 0;
  double maxMove = 0;
};

class Descent {
 public:
  Descent(const SequenceVoxels& voxels, std::vector<Points>& c, const Neighbourhoods& n,
          double beta)
      : voxels_(voxels), c_(c), n_(n), beta_(beta) {
    int64_t total = 0;
    for (const VoxelGrid& g : voxels.grids)
      total += g.occupiedCount();
    // Keep the voxel lists between sweeps when they fit in a few hundred megabytes, with
    // their assignments: a sweep moves centers little, so the next one re-searches only the
    // voxels near cells that changed.
    if (total <= 8'000'000) {
      for (const VoxelGrid& g : voxels.grids)
        cached_.push_back(voxelSetOf(g));
      for (const VoxelSet& set : cached_)
        assignments_.push_back(std::make_unique<IncrementalAssignment>(set));
    }
  }

  // One Gauss–Seidel pass over the frames; moves the centers when `move`.
  SweepResult sweep(bool move, const Progress& progress, double from, double to) {
    SweepResult result;
    const size_t F = c_.size();
    const int K = static_cast<int>(c_[0].rows());
    for (size_t f = 0; f < F; ++f) {
      report(progress, from + (to - from) * static_cast<double>(f) / static_cast<double>(F),
             "refining");
      std::vector<CellMoments> cells;
      if (cached_.empty()) {
        // Searched around the previous voxel's center: faster than a k-d tree query each.
        const VoxelSet set = voxelSetOf(voxels_.grids[f]);
        IncrementalAssignment assignment(set);
        assignment.update(c_[f]);
        cells = assignment.cellMeans();
      } else {
        assignments_[f]->update(c_[f]);
        cells = assignments_[f]->cellMeans();
      }
      Points next = c_[f];
      std::vector<double> energy(static_cast<size_t>(K)), moved(static_cast<size_t>(K));
      tbb::parallel_for(0, K, [&](int i) {
        const Eigen::Vector3d c = c_[f].row(i).cast<double>().transpose();
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        double terms = 0, e = 0;
        for (const size_t g : {f - 1, f + 1}) {
          if (g >= F) continue;  // f − 1 wraps for f = 0
          const RigidTransform T = kabsch(c_[g], c_[f], n_.rows(i), n_.weights(i));
          const Eigen::Vector3d p =
              (T.rotation * c_[g].row(i).transpose() + T.translation).cast<double>();
          sum += p;
          terms += 1;
          e += 0.5 * (c - p).squaredNorm();
        }
        if (cells[i].count > 0) {
          sum += beta_ * cells[i].mean;
          terms += beta_;
          e += 0.5 * beta_ * (c - cells[i].mean).squaredNorm();
        }
        energy[i] = e;
        if (terms == 0) return;
        const Eigen::Vector3d target = sum / terms;
        moved[i] = (target - c).norm();
        next.row(i) = target.cast<float>().transpose();
      });
      // Summed in center order, so the figures do not depend on scheduling.
      for (int i = 0; i < K; ++i) {
        result.energy += energy[i];
        result.maxMove = std::max(result.maxMove, moved[i]);
      }
      if (move) c_[f] = std::move(next);
    }
    return result;
  }

 private:
  const SequenceVoxels& voxels_;
  std::vector<Points>& c_;
  const Neighbourhoods& n_;
  double beta_;
  std::vector<VoxelSet> cached_;
  std::vector<std::unique_ptr<IncrementalAssignment>> assignments_;  // one per cached frame
};

}  // namespace

RefinementResult refineTracking(const SequenceVoxels& voxels, const std::vector<Points>& centers,
                                const TrackingSettings& settings, const RefinementOptions& options,
                                const Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  if (centers.size() != voxels.grids.size())
    throw Error("refine: " + std::to_string(centers.size()) + " frames of centers for " +
                std::to_string(voxels.grids.size()) + " grids");
  if (centers.empty()) throw Error("refine: the sequence has no frames");
  for (size_t f = 1; f < centers.size(); ++f)
    if (centers[f].rows() != centers[0].rows())
      throw Error("refine: frame " + std::to_string(f) + " has " +
                  std::to_string(centers[f].rows()) + " centers, frame 0 has " +
                  std::to_string(centers[0].rows()));

  RefinementResult r;
  r.dropped = irregularCenters(centers, options);
  std::vector<char> drop(static_cast<size_t>(centers[0].rows()), 0);
  for (int i : r.dropped)
    drop[i] = 1;
  for (int i = 0; i < static_cast<int>(drop.size()); ++i)
    if (!drop[i]) r.kept.push_back(i);
  const int K = static_cast<int>(r.kept.size());
  r.centers.resize(centers.size());
  for (size_t f = 0; f < centers.size(); ++f) {
    r.centers[f].resize(K, 3);
    for (int k = 0; k < K; ++k)
      r.centers[f].row(k) = centers[f].row(r.kept[k]);
  }

  const Neighbourhoods n = neighbourhoodsOf(r.centers, meanCenterSpacing(r.centers[0]), settings);
  Descent descent(voxels, r.centers, n, settings.beta);
  const int sweeps = std::max(0, options.sweeps);
  const double share = 1.0 / (sweeps + 2);
  r.energyBefore = descent.sweep(false, progress, 0, share).energy;
  const double threshold = options.tolerance * voxels.voxelSize;
  for (int s = 0; s < sweeps; ++s) {
    r.lastMove = descent.sweep(true, progress, share * (s + 1), share * (s + 2)).maxMove;
    r.sweeps = s + 1;
    if (r.lastMove < threshold) break;
  }
  r.energyAfter = descent.sweep(false, progress, 1 - share, 1).energy;

  r.transforms.resize(centers.size());
  r.transforms[0].assign(static_cast<size_t>(K), RigidTransform{});
  for (size_t f = 1; f < centers.size(); ++f) {
    r.transforms[f].resize(static_cast<size_t>(K));
    tbb::parallel_for(0, K, [&](int i) {
      r.transforms[f][i] = kabsch(r.centers[f - 1], r.centers[f], n.rows(i), n.weights(i));
    });
  }
  report(progress, 1.0, "refining");
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace tvm
