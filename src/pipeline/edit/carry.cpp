#include "pipeline/edit/carry.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <numeric>

#include "pipeline/geometry/kabsch.h"

namespace tvm {
namespace {

Points gather(const CenterPositions& positions, int frame, std::span<const int32_t> ids) {
  Points p(static_cast<Eigen::Index>(ids.size()), 3);
  for (size_t i = 0; i < ids.size(); ++i)
    p.row(i) = positions(frame, ids[i]).transpose();
  return p;
}

RigidTransform compose(const RigidTransform& second, const RigidTransform& first) {
  RigidTransform t;
  t.rotation = second.rotation * first.rotation;
  t.translation = second.rotation * first.translation + second.translation;
  return t;
}

}  // namespace

std::vector<int32_t> nearestNeighbors(const CenterPositions& positions, int frame, int centers,
                                      int effector, int k) {
  const Eigen::Vector3f e = positions(frame, effector);
  std::vector<std::pair<float, int32_t>> d(centers);
  for (int j = 0; j < centers; ++j)
    d[j] = {j == effector ? -1.0f : (positions(frame, j) - e).squaredNorm(), j};
  const int n = std::clamp(k, 1, centers);
  std::partial_sort(d.begin(), d.begin() + n, d.end());
  std::vector<int32_t> ids(n);
  for (int i = 0; i < n; ++i)
    ids[i] = d[i].second;
  return ids;
}

std::vector<int32_t> mostAffineNeighbors(std::span<const float> affinity, int effector, int k) {
  std::vector<std::pair<float, int32_t>> a;
  for (int j = 0; j < static_cast<int>(affinity.size()); ++j)
    if (j == effector || affinity[j] > 0) a.push_back({j == effector ? -2.0f : -affinity[j], j});
  const int n = std::clamp(k, 1, static_cast<int>(a.size()));
  std::partial_sort(a.begin(), a.begin() + n, a.end());
  std::vector<int32_t> ids(n);
  for (int i = 0; i < n; ++i)
    ids[i] = a[i].second;
  return ids;
}

std::vector<RigidTransform> carryTransforms(const CenterPositions& positions, int frames,
                                            int centers, int frame, int effector,
                                            const CarrySettings& settings,
                                            std::span<const float> affinity) {
  std::vector<RigidTransform> a(frames);
  if (settings.method == CarryMethod::Rigid && !affinity.empty()) {
    const std::vector<int32_t> ids = mostAffineNeighbors(affinity, effector, settings.neighbors);
    std::vector<float> w(ids.size());
    for (size_t i = 0; i < ids.size(); ++i)
      w[i] = ids[i] == effector ? 1.0f : affinity[ids[i]];
    const Points from = gather(positions, frame, ids);
    tbb::parallel_for(0, frames, [&](int g) {
      if (g != frame) a[g] = kabsch(from, gather(positions, g, ids), {}, w);
    });
    return a;
  }
  const std::vector<int32_t> ids =
      nearestNeighbors(positions, frame, centers, effector, settings.neighbors);
  // step[g]: Kabsch from g's neighbour to g (g − 1 → g after the edited frame, g + 1 → g
  // before it); independent, so parallel, then chained in order.
  std::vector<RigidTransform> step(frames);
  tbb::parallel_for(0, frames, [&](int g) {
    if (g == frame) return;
    const int from = g > frame ? g - 1 : g + 1;
    step[g] = kabsch(gather(positions, from, ids), gather(positions, g, ids));
  });
  for (int g = frame + 1; g < frames; ++g)
    a[g] = compose(step[g], a[g - 1]);
  for (int g = frame - 1; g >= 0; --g)
    a[g] = compose(step[g], a[g + 1]);
  return a;
}

}  // namespace tvm
