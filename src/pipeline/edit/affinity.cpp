#include "pipeline/edit/affinity.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>

#include "pipeline/geometry/point_index.h"

namespace tvm {

TrajectoryAffinity::TrajectoryAffinity(std::vector<const Points*> frames, AffinitySettings settings)
    : frames_(std::move(frames)), settings_(settings) {}

// Both caches compute outside any lock and isolated: a thread waiting for its parallel loop
// must not pick up a task that asks for affinity again, and a reader on another thread (the
// GUI's falloff while a commit computes its row) waits for nobody's computation but its own.
double TrajectoryAffinity::spacing() const {
  std::call_once(spacingOnce_, [&] {
    std::vector<double> perFrame(frames_.size(), 0.0);
    tbb::this_task_arena::isolate([&] {
      tbb::parallel_for(0, static_cast<int>(frames_.size()), [&](int f) {
        const Points& c = *frames_[f];
        if (c.rows() < 2) return;
        const PointIndex index(c);
        double sum = 0;
        for (int i = 0; i < c.rows(); ++i) {
          int32_t ids[2];
          float d2[2];
          index.nearest(c.row(i).data(), 2, ids, d2);
          sum += std::sqrt(static_cast<double>(d2[1]));
        }
        perFrame[f] = sum / static_cast<double>(c.rows());
      });
    });
    double total = 0;
    for (double s : perFrame)
      total += s;  // in frame order: deterministic
    spacing_ = frames_.empty() ? 0.0 : total / static_cast<double>(frames_.size());
  });
  return spacing_;
}

std::unique_ptr<std::vector<float>> TrajectoryAffinity::computeRow(int effector) const {
  double s = spacing();
  if (!(s > 0)) s = 1.0;  // all centers coincide: any scale will do, but never 0/0
  const int k = frames_.empty() ? 0 : static_cast<int>(frames_.front()->rows());
  const int nf = static_cast<int>(frames_.size());
  auto values = std::make_unique<std::vector<float>>(k);
  const double distanceUnit = settings_.distanceScale * s;
  const double motionUnit = settings_.motionScale * settings_.motionScale * s * s;
  tbb::this_task_arena::isolate([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, k, 256), [&](const tbb::blocked_range<int>& r) {
      for (int j = r.begin(); j < r.end(); ++j) {
        double maxDistance = 0, maxOpposing = 0;
        for (int f = 0; f < nf; ++f) {
          const Points& c = *frames_[f];
          const Eigen::Vector3d e = c.row(effector).transpose().cast<double>();
          const Eigen::Vector3d p = c.row(j).transpose().cast<double>();
          maxDistance = std::max(maxDistance, (p - e).norm());
          if (f + 1 < nf) {
            const Points& n = *frames_[f + 1];
            const Eigen::Vector3d ue = n.row(effector).transpose().cast<double>() - e;
            const Eigen::Vector3d uj = n.row(j).transpose().cast<double>() - p;
            maxOpposing = std::max(maxOpposing, -ue.dot(uj));
          }
        }
        const double x = maxDistance / distanceUnit;
        const double y = motionUnit > 0 ? maxOpposing / motionUnit : 0.0;
        (*values)[j] = static_cast<float>(std::exp(-(x * x) - (y * y)));
      }
    });
  });
  (*values)[effector] = 1.0f;
  return values;
}

std::span<const float> TrajectoryAffinity::row(int effector) const {
  {
    std::lock_guard lock(mutex_);
    if (auto found = rows_.find(effector); found != rows_.end()) return *found->second;
  }
  std::unique_ptr<std::vector<float>> values = computeRow(effector);
  std::lock_guard lock(mutex_);
  // Two threads may have computed the same row (the same values): the first one stored stays,
  // so a span handed out never dangles.
  const auto [at, inserted] = rows_.try_emplace(effector, std::move(values));
  return *at->second;
}

}  // namespace tvm
