#include "pipeline/edit/mirror_stroke.h"

#include <algorithm>

namespace tvm {

namespace {

struct Mirror {
  const MirrorPlane& plane;
  const std::vector<int32_t>& map;

  int32_t center(int32_t c) const { return c < 0 ? c : map[c]; }
  std::vector<int32_t> centers(const std::vector<int32_t>& list) const {
    std::vector<int32_t> out;
    for (int32_t c : list)
      if (std::find(out.begin(), out.end(), map[c]) == out.end()) out.push_back(map[c]);
    return out;
  }
  Eigen::Quaternionf rotation(const Eigen::Quaternionf& q) const {
    // S R S of a turn by θ about a is a turn by −θ about S a.
    Eigen::Quaternionf r;
    r.w() = q.w();
    r.vec() = -plane.reflectVector(q.vec());
    return r;
  }
  DualQuaternion motion(const DualQuaternion& q) const {
    RigidTransform t = q.normalized().toRigid();
    const Eigen::Matrix3f s = plane.matrix();
    RigidTransform m;
    m.rotation = s * t.rotation * s;
    // x ↦ S (R (S x + 2 d n) + t) + 2 d n, S's affine part being x ↦ S x + 2 d n.
    const Eigen::Vector3f shift = 2.0f * plane.offset * plane.normal;
    m.translation = s * (t.rotation * shift + t.translation) + shift;
    return DualQuaternion::fromRigid(m);
  }

  Operation operator()(const TranslateCenter& op) const {
    return TranslateCenter{center(op.center), plane.reflectVector(op.translation)};
  }
  Operation operator()(const TranslateCenters& op) const {
    return TranslateCenters{centers(op.centers), plane.reflectVector(op.translation)};
  }
  Operation operator()(const RotateAbout& op) const {
    RotateAbout m = op;
    m.axis = plane.reflectVector(op.axis);
    m.angle = -op.angle;
    m.pivotCenter = center(op.pivotCenter);
    m.pivotPoint = plane.reflect(op.pivotPoint);
    return m;
  }
  Operation operator()(const ScaleAbout& op) const {
    return ScaleAbout{center(op.center), op.factor};
  }
  Operation operator()(const RigidPerCenter& op) const {
    RigidPerCenter m;
    for (size_t i = 0; i < op.centers.size(); ++i) {
      const int32_t c = map[op.centers[i]];
      if (std::find(m.centers.begin(), m.centers.end(), c) != m.centers.end()) continue;
      m.centers.push_back(c);
      m.motions.push_back(motion(op.motions[i]));
    }
    return m;
  }
  Operation operator()(const RigidEffector& op) const {
    return RigidEffector{center(op.center), rotation(op.rotation),
                         plane.reflectVector(op.translation)};
  }
  Operation operator()(const BoneRotate& op) const {
    BoneRotate m = op;
    m.from = plane.reflect(op.from);
    m.to = plane.reflect(op.to);
    m.angle = -op.angle;
    m.centers = centers(op.centers);
    m.farCenter = center(op.farCenter);
    return m;
  }
};

}  // namespace

Stroke mirroredStroke(const Stroke& stroke, const Points& positions, const MirrorPlane& plane) {
  const std::vector<int32_t> map = mirroredCenterMap(positions, plane);
  Stroke m = stroke;
  m.mirror.reset();
  m.operation = std::visit(Mirror{plane, map}, stroke.operation);
  if (stroke.anchor) m.anchor = plane.reflect(*stroke.anchor);
  if (!stroke.brush.paint.empty())
    for (size_t j = 0; j < map.size(); ++j)
      m.brush.paint[j] = stroke.brush.paint[map[j]];
  std::vector<char> locked(map.size(), 0);
  for (int32_t c : stroke.brush.locked)
    locked[c] = 1;
  m.brush.locked.clear();
  for (size_t j = 0; j < map.size(); ++j)
    if (locked[j] || locked[map[j]]) m.brush.locked.push_back(static_cast<int32_t>(j));
  // The anisotropy is a metric on directions: reflected, S A S.
  m.brush.anisotropy = plane.matrix() * stroke.brush.anisotropy * plane.matrix();
  return m;
}

}  // namespace tvm
