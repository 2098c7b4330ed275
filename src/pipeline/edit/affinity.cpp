#include "pipeline/edit/affinity.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "pipeline/geometry/point_index.h"

namespace tvm {

TrajectoryAffinity::TrajectoryAffinity(std::vector<const Points*> frames, AffinitySettings settings)
    : frames_(std::move(frames)), settings_(settings) {}

double TrajectoryAffinity::spacing() const {
  std::lock_guard lock(mutex_);
  if (spacing_ >= 0) return spacing_;
  std::vector<double> perFrame(frames_.size(), 0.0);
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
  double total = 0;
  for (double s : perFrame)
    total += s;  // in frame order: deterministic
  spacing_ = frames_.empty() ? 0.0 : total / static_cast<double>(frames_.size());
  return spacing_;
}

std::span<const float> TrajectoryAffinity::row(int effector) const {
  double s = spacing();
  std::lock_guard lock(mutex_);
  auto found = rows_.find(effector);
  if (found != rows_.end()) return *found->second;
  if (!(s > 0)) s = 1.0;  // all centers coincide: any scale will do, but never 0/0
  const int k = frames_.empty() ? 0 : static_cast<int>(frames_.front()->rows());
  const int nf = static_cast<int>(frames_.size());
  auto values = std::make_unique<std::vector<float>>(k);
  const double distanceUnit = settings_.distanceScale * s;
  const double motionUnit = settings_.motionScale * settings_.motionScale * s * s;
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
  (*values)[effector] = 1.0f;
  auto& stored = rows_[effector] = std::move(values);
  return *stored;
}

}  // namespace tvm
