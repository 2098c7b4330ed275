#include "pipeline/edit/operation.h"

#include <cmath>
#include <sstream>

namespace tvm {

const EnumNames<CarryMethod>& carryMethodNames() {
  static constexpr EnumName<CarryMethod> kNames[] = {{CarryMethod::ChainedKabsch, "chained-kabsch"},
                                                     {CarryMethod::Rigid, "rigid"}};
  // Edit logs, presets and command lines from before the rename.
  static constexpr EnumName<CarryMethod> kAliases[] = {{CarryMethod::ChainedKabsch, "published"}};
  static constexpr EnumNames<CarryMethod> kTable{"carry method", kNames, kAliases};
  return kTable;
}

std::string_view toString(CarryMethod method) {
  return carryMethodNames().name(method);
}

CarryMethod carryMethodFromString(std::string_view name) {
  return carryMethodNames().parse(name);
}

namespace {

std::string vec(const Eigen::Vector3f& v) {
  std::ostringstream s;
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

struct Describer {
  std::string operator()(const TranslateCenter& op) const {
    return "translate center " + std::to_string(op.center) + " by " + vec(op.translation);
  }
  std::string operator()(const TranslateCenters& op) const {
    return "translate " + std::to_string(op.centers.size()) + " centers by " + vec(op.translation);
  }
  std::string operator()(const RotateAbout& op) const {
    std::ostringstream s;
    s << "rotate " << op.angle * 180.0 / 3.14159265358979323846 << "° about " << vec(op.axis)
      << " through "
      << (op.pivotCenter >= 0 ? "center " + std::to_string(op.pivotCenter) : vec(op.pivotPoint));
    return s.str();
  }
  std::string operator()(const ScaleAbout& op) const {
    std::ostringstream s;
    s << "scale by " << op.factor << " about center " << op.center;
    return s.str();
  }
  std::string operator()(const RigidPerCenter& op) const {
    return "rigid motions of " + std::to_string(op.centers.size()) + " centers";
  }
  std::string operator()(const RigidEffector& op) const {
    const Eigen::AngleAxisf turn(op.rotation.normalized());
    std::ostringstream s;
    s << "move center " << op.center << " by " << vec(op.translation) << " turning "
      << turn.angle() * 180.0 / 3.14159265358979323846 << "° about " << vec(turn.axis());
    return s.str();
  }
  std::string operator()(const BoneRotate& op) const {
    std::ostringstream s;
    s << "bend ";
    if (!op.centers.empty())
      s << op.centers.size() << " centers";
    else if (op.farCenter >= 0)
      s << "the centers moving with center " << op.farCenter;
    else
      s << "the painted centers";
    s << " by " << op.angle * 180.0 / 3.14159265358979323846 << "° about the axis through "
      << vec(op.from) << " and " << vec(op.to);
    return s.str();
  }
};

}  // namespace

std::string describe(const Stroke& stroke) {
  std::string text = std::visit(Describer{}, stroke.operation);
  if (stroke.anchor) text += " at the surface point " + vec(*stroke.anchor);
  text += " in frame " + std::to_string(stroke.frame);
  if (stroke.mirror) text += ", mirrored";
  if (stroke.carry.amount.animated()) text += ", animated";
  return text;
}

LocalMotion LocalMotion::conjugated(const RigidTransform& a) const {
  const Eigen::Quaternionf ra(a.rotation);
  LocalMotion m;
  m.pivot = a.rotation * pivot + a.translation;
  m.rotation = (ra * rotation * ra.conjugate()).normalized();
  if (translationOnly()) m.rotation = Eigen::Quaternionf::Identity();  // keep it exact
  m.scale = scale;
  m.translation = a.rotation * translation;
  return m;
}

Eigen::Vector3f LocalMotion::partial(float w, const Eigen::Vector3f& p,
                                     Eigen::Quaternionf& turn) const {
  turn = Eigen::Quaternionf::Identity().slerp(w, rotation);
  const float s = 1.0f + w * (scale - 1.0f);
  return pivot + s * (turn * (p - pivot)) + w * translation;
}

bool movesNothing(const Operation& operation) {
  return std::visit(
      [](const auto& op) {
        using T = std::decay_t<decltype(op)>;
        if constexpr (std::is_same_v<T, TranslateCenter> || std::is_same_v<T, TranslateCenters>) {
          return op.translation.isZero(0.0f);
        } else if constexpr (std::is_same_v<T, RotateAbout>) {
          return op.angle == 0.0f;
        } else if constexpr (std::is_same_v<T, ScaleAbout>) {
          return op.factor == 1.0f;
        } else if constexpr (std::is_same_v<T, RigidEffector>) {
          const Eigen::Vector4f q = op.rotation.normalized().coeffs();
          const bool still = q.head<3>().isZero(0.0f);
          return still && op.translation.isZero(0.0f);
        } else if constexpr (std::is_same_v<T, BoneRotate>) {
          return op.angle == 0.0f;
        } else {
          return op.centers.empty();
        }
      },
      operation);
}

}  // namespace tvm
