#include "pipeline/edit/stroke_flow.h"

#include <algorithm>
#include <cmath>

#include "pipeline/edit/fold_guard.h"
#include "pipeline/edit/surface_anchor.h"

namespace tvm {

namespace {

// The n-th root of a motion: n of them in a row, each about where the pivot has got to, make
// the whole motion.
LocalMotion stepOf(const LocalMotion& m, int n) {
  LocalMotion s = m;
  if (n == 1) return s;
  s.rotation = Eigen::Quaternionf::Identity().slerp(1.0f / n, m.rotation);
  if (m.translationOnly()) s.rotation = Eigen::Quaternionf::Identity();
  s.scale = std::pow(m.scale, 1.0f / n);
  s.translation = m.translation / static_cast<float>(n);
  return s;
}

struct Origins {
  std::vector<Eigen::Vector3f> points;
  Eigen::Vector3f pivot;
};

Origins originsOf(const FlowFrame& in, const Points& positions,
                  const std::optional<Eigen::Vector3f>& anchor) {
  Origins o;
  o.pivot = in.motion.pivot;
  if (in.pivotIsEffector) o.pivot = positions.row(in.effectors.front()).transpose();
  if (anchor) {
    o.points.push_back(*anchor);
    return o;
  }
  for (int32_t e : in.effectors)
    o.points.push_back(positions.row(e).transpose());
  if (in.fixedOrigin) o.points.push_back(*in.fixedOrigin);
  return o;
}

// The farthest the whole motion takes a center the brush reaches.
double reach(const LocalMotion& m, const Points& positions, std::span<const float> weights) {
  double most = 0;
  for (Eigen::Index j = 0; j < positions.rows(); ++j) {
    if (weights[j] == 0) continue;
    const Eigen::Vector3f p = positions.row(j).transpose();
    const Eigen::Vector3f moved = m.pivot + m.scale * (m.rotation * (p - m.pivot)) + m.translation;
    most = std::max(most, static_cast<double>((moved - p).norm()));
  }
  return most;
}

}  // namespace

FlowResult flowFrame(const FlowFrame& in, const Brush& brush, std::span<const float> affinity,
                     const BindingSettings& binding) {
  FlowResult out;
  out.positions = in.positions;
  out.rotations = in.rotations;
  out.touched.assign(in.positions.rows(), 0);
  if (in.window == 0) return out;
  std::optional<Eigen::Vector3f> anchor = in.anchor;
  AnchorBinding bound;
  if (anchor) bound = bindAnchor(in.positions, *anchor, binding);

  std::vector<float> weights;
  Origins origins = originsOf(in, out.positions, anchor);
  spreadWeights(out.positions, origins.points, brush, affinity, weights);
  AnchorGain gain;
  if (anchor) gain = anchorGain(bound, weights);
  LocalMotion whole = in.motion;
  whole.pivot = origins.pivot;
  const FlowPlan plan = brush.noFold ? planFlow(reach(whole, out.positions, weights) * in.window,
                                                brushSlope(brush) * std::max(1.0f, gain.gain))
                                     : FlowPlan{};
  out.report.flowSteps = plan.steps;
  out.report.foldsAvoided = plan.wouldFold;
  out.report.follow = gain.follow;

  const bool translation = in.motion.translationOnly();
  for (int step = 0; step < plan.steps; ++step) {
    if (step > 0) {
      origins = originsOf(in, out.positions, anchor);
      spreadWeights(out.positions, origins.points, brush, affinity, weights);
      if (anchor) gain = anchorGain(bound, weights);
      out.report.follow = std::min(out.report.follow, gain.follow);
    }
    LocalMotion m = stepOf(in.motion, plan.steps);
    m.pivot = origins.pivot;
    Eigen::Vector3f anchorShift = Eigen::Vector3f::Zero();
    const Points before = anchor ? out.positions : Points();
    for (Eigen::Index j = 0; j < out.positions.rows(); ++j) {
      float w = weights[j];
      if (anchor) w = std::min(1.0f, gain.gain * w);
      w *= in.window;
      if (w == 0) continue;
      out.touched[j] = 1;
      if (translation) {
        out.positions.row(j) += w * m.translation.transpose();
      } else {
        Eigen::Quaternionf turn;
        out.positions.row(j) = m.partial(w, out.positions.row(j).transpose(), turn).transpose();
        out.rotations[j] = (turn * out.rotations[j]).normalized();
      }
    }
    // The anchor moves as the surface there does: with its bound centers.
    if (anchor) {
      for (size_t i = 0; i < bound.centers.size(); ++i) {
        const int32_t c = bound.centers[i];
        anchorShift += bound.weights[i] * (out.positions.row(c) - before.row(c)).transpose();
      }
      *anchor += anchorShift;
    }
  }
  return out;
}

}  // namespace tvm
