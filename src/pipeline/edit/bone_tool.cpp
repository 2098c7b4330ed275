#include "pipeline/edit/bone_tool.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "pipeline/geometry/kabsch.h"
#include "pipeline/model/error.h"

namespace tvm {

namespace {

// exp(−(Δ_j / s)²), Δ_j = max − min over frames of ‖c_j − c_far‖.
std::vector<float> rigidityTo(int far, const CenterPositions& positions, int frames, int centers,
                              double spacing) {
  std::vector<float> lo(centers, std::numeric_limits<float>::infinity()), hi(centers, 0.0f);
  for (int f = 0; f < frames; ++f) {
    const Eigen::Vector3f e = positions(f, far);
    for (int j = 0; j < centers; ++j) {
      const float d = (positions(f, j) - e).norm();
      lo[j] = std::min(lo[j], d);
      hi[j] = std::max(hi[j], d);
    }
  }
  std::vector<float> a(centers);
  for (int j = 0; j < centers; ++j) {
    const double x = (hi[j] - lo[j]) / spacing;
    a[j] = static_cast<float>(std::exp(-x * x));
  }
  return a;
}

}  // namespace

std::vector<float> boneAssignment(const BoneRotate& bone, const Brush& brush,
                                  const CenterPositions& positions, int frames, int centers,
                                  double spacing) {
  std::vector<float> a(centers, 0.0f);
  if (!bone.centers.empty()) {
    for (int32_t c : bone.centers)
      a[c] = 1.0f;
  } else if (bone.farCenter >= 0) {
    a = rigidityTo(bone.farCenter, positions, frames, centers, spacing);
  } else if (!brush.paint.empty()) {
    a = brush.paint;
  } else {
    throw Error("the bone has no centers: list them, name the far center or paint weights");
  }
  for (float& w : a)
    w = std::abs(w * brush.strength) < brush.negligible ? 0.0f : w * brush.strength;
  for (int32_t c : brush.locked)
    a[c] = 0.0f;
  return a;
}

int boneEffector(std::span<const float> assignment, const Points& centers,
                 const Eigen::Vector3f& from) {
  int effector = 0;
  float best = std::numeric_limits<float>::infinity();
  for (Eigen::Index c = 0; c < centers.rows(); ++c) {
    const float d = (centers.row(c).transpose() - from).squaredNorm();
    if (assignment[c] > 0 && d < best) best = d, effector = static_cast<int>(c);
  }
  return effector;
}

std::vector<RigidTransform> boneCarry(const CenterPositions& positions, int frames, int centers,
                                      int frame, std::span<const float> assignment) {
  std::vector<int> rows;
  std::vector<float> weights;
  for (int j = 0; j < centers; ++j)
    if (assignment[j] > 0) rows.push_back(j), weights.push_back(assignment[j]);
  auto frameCenters = [&](int g) {
    Points p(centers, 3);
    for (int j : rows)
      p.row(j) = positions(g, j).transpose();
    return p;
  };
  const Points from = frameCenters(frame);
  std::vector<RigidTransform> carry(frames);
  for (int g = 0; g < frames; ++g)
    if (g != frame && !rows.empty()) carry[g] = kabsch(from, frameCenters(g), rows, weights);
  return carry;
}

FlowResult boneFrame(const Points& positions, const std::vector<Eigen::Quaternionf>& rotations,
                     const BoneRotate& bone, const RigidTransform& carry,
                     std::span<const float> assignment, float window) {
  FlowResult out;
  out.positions = positions;
  out.rotations = rotations;
  out.touched.assign(positions.rows(), 0);
  const Eigen::Vector3f from = carry.rotation * bone.from + carry.translation;
  const Eigen::Vector3f axis = (carry.rotation * (bone.to - bone.from)).normalized();
  for (Eigen::Index j = 0; j < positions.rows(); ++j) {
    const float share = assignment[j] * window;
    if (share == 0) continue;
    const Eigen::Quaternionf turn(Eigen::AngleAxisf(share * bone.angle, axis));
    out.positions.row(j) = (from + turn * (positions.row(j).transpose() - from)).transpose();
    out.rotations[j] = (turn * rotations[j]).normalized();
    out.touched[j] = 1;
  }
  return out;
}

}  // namespace tvm
