#pragma once
// What a stroke does in the frame it was made in. A stroke = an operation + a brush (how it
// spreads within a frame) + carry settings (how it reaches the other frames).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "pipeline/edit/amount_curve.h"
#include "pipeline/edit/brush.h"
#include "pipeline/edit/dual_quaternion.h"
#include "pipeline/edit/mirror_plane.h"
#include "pipeline/edit/time_window.h"
#include "pipeline/model/enum_names.h"

namespace tvm {

// Move one effector center by `translation` (the published edit).
struct TranslateCenter {
  int32_t center = 0;
  Eigen::Vector3f translation = Eigen::Vector3f::Zero();
};

// Move selected centers by one translation; the brush spreads from the nearest of them.
struct TranslateCenters {
  std::vector<int32_t> centers;
  Eigen::Vector3f translation = Eigen::Vector3f::Zero();
};

// Turn about an axis through a pivot: a center (pivotCenter ≥ 0) or a point.
struct RotateAbout {
  Eigen::Vector3f axis = Eigen::Vector3f::UnitY();  // need not be unit
  float angle = 0;                                  // radians, right-handed about axis
  int32_t pivotCenter = -1;
  Eigen::Vector3f pivotPoint = Eigen::Vector3f::Zero();
};

// Grow (factor > 1) or shrink a region about a center.
struct ScaleAbout {
  int32_t center = 0;
  float factor = 1;
};

// A rigid motion per effector with fixed anchors (the reference editor's edit files):
// centers[i] moves by motions[i]; identity motions are anchors; centers not listed follow
// a blend of the listed ones' motions (nearer ones more, by the brush radius).
struct RigidPerCenter {
  std::vector<int32_t> centers;
  std::vector<DualQuaternion> motions;
};

// Move one effector center rigidly: turn by `rotation` about where the center is, then
// translate by `translation` — a 6-DoF grab (a VR controller's motion while it holds the
// center: x ↦ c + R (x − c) + t); the brush spreads it as the other operations.
struct RigidEffector {
  int32_t center = 0;
  Eigen::Quaternionf rotation = Eigen::Quaternionf::Identity();  // need not be unit
  Eigen::Vector3f translation = Eigen::Vector3f::Zero();
};

// The bone tool: the centers assigned to a bone turn rigidly by `angle` about the axis through
// `from` and `to` (right-handed about to − from), e.g. a forearm about the elbow. A center's
// share of the turn is its assignment: 1 for the listed `centers`; without a list, how
// rigidly it moves with `farCenter` (the bone's far end, bone_tool.h); without either, the
// brush's paint.
// The brush's falloff plays no part (locks and strength do). The axis is carried to the
// other frames by the assigned centers' own rigid motion (weighted Kabsch from the edited
// frame), whatever the carry method says.
struct BoneRotate {
  Eigen::Vector3f from = Eigen::Vector3f::Zero();
  Eigen::Vector3f to = Eigen::Vector3f::UnitX();
  float angle = 0;  // radians
  std::vector<int32_t> centers;
  int32_t farCenter = -1;
};

using Operation = std::variant<TranslateCenter, TranslateCenters, RotateAbout, ScaleAbout,
                               RigidPerCenter, RigidEffector, BoneRotate>;

enum class CarryMethod {
  // The effector's k nearest centers, Kabsch-fitted from each frame to the next and chained
  // outwards from the edited frame; t ← R t (the published editor's carry)
  ChainedKabsch,
  Rigid  // k most affine neighbours, weighted Kabsch to each frame, whole motion
};

// "chained-kabsch" (read also as "published", its name before) and "rigid".
const EnumNames<CarryMethod>& carryMethodNames();
std::string_view toString(CarryMethod method);
CarryMethod carryMethodFromString(std::string_view name);  // throws Error

struct CarrySettings {
  CarryMethod method = CarryMethod::ChainedKabsch;
  int neighbors = 8;  // Kabsch neighbours (the effector included)
  TimeWindow window;
  AmountCurve amount;  // multiplies the window's factor frame by frame (none: 1)
};

struct Stroke {
  int frame = 0;
  Operation operation;
  Brush brush;
  CarrySettings carry;
  // A surface point of `frame` the edit is anchored at (the grab tools): the brush spreads
  // from it instead of from the effector, and its weights are raised so that the point itself
  // moves with the full edit (see surface_anchor.h). The operation's center still carries the
  // edit to the other frames.
  std::optional<Eigen::Vector3f> anchor;
  // Symmetry: the stroke is also applied, mirrored across this plane, to the mirrored centers
  // (mirror_plane.h), as one step.
  std::optional<MirrorPlane> mirror;
};

// "translate center 12 in frame 0 by (…)": for the history list.
std::string describe(const Stroke& stroke);

// True when the operation moves nothing (a click without a drag, a zero typed value).
bool movesNothing(const Operation& operation);

// A motion acting on one frame: x ↦ pivot + scale · R (x − pivot) + translation. Applied with
// a weight w ∈ [0, 1] it is the fraction w of itself: R^w (slerp), 1 + w (scale − 1), w t.
struct LocalMotion {
  Eigen::Vector3f pivot = Eigen::Vector3f::Zero();
  Eigen::Quaternionf rotation = Eigen::Quaternionf::Identity();
  float scale = 1;
  Eigen::Vector3f translation = Eigen::Vector3f::Zero();

  bool translationOnly() const {
    return scale == 1 && rotation.coeffs() == Eigen::Vector4f(0, 0, 0, 1);
  }
  // The motion seen in another frame: A ∘ this ∘ A⁻¹.
  LocalMotion conjugated(const RigidTransform& a) const;
  // The fraction w of the motion applied to p; `turn` gets the rotation it turns by.
  Eigen::Vector3f partial(float w, const Eigen::Vector3f& p, Eigen::Quaternionf& turn) const;
};

}  // namespace tvm
