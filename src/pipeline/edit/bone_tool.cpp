#include "pipeline/edit/bone_tool.h"

#include <string>

#include "pipeline/geometry/kabsch.h"
#include "pipeline/model/error.h"

namespace tvm {

std::vector<float> boneAssignment(const BoneRotate& bone, const Brush& brush,
                                  std::span<const float> farAffinity, int centers) {
  std::vector<float> a(centers, 0.0f);
  if (!bone.centers.empty()) {
    for (int32_t c : bone.centers)
      a[c] = 1.0f;
  } else if (bone.farCenter >= 0) {
    for (int j = 0; j < centers; ++j)
      a[j] = farAffinity[j];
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
