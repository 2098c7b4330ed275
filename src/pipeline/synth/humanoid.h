#pragma once
// The sample body: capsules and ellipsoids attached to the skeleton's bones, blended with a
// smooth minimum into one signed distance field (negative inside), and smooth bone weights
// from the distances to the primitives. Each primitive is evaluated in its bone's rest frame,
// so a limb away from its joints moves exactly rigidly with its bone.
#include <Eigen/Core>
#include <vector>

#include "pipeline/synth/skeleton.h"

namespace tvm::synth {

struct Primitive {
  enum class Kind { Capsule, Ellipsoid };
  Kind kind = Kind::Capsule;
  int bone = 0;
  // Capsule: segment a–b (rest space), radius ra at a tapering linearly to rb at b.
  Eigen::Vector3f a = Eigen::Vector3f::Zero(), b = Eigen::Vector3f::Zero();
  float ra = 0, rb = 0;
  // Ellipsoid: center and semi-axes along the rest-space axes.
  Eigen::Vector3f center = Eigen::Vector3f::Zero(), radii = Eigen::Vector3f::Ones();

  // Approximate signed distance at a rest-space point (exact on the capsule's axis
  // directions and the ellipsoid's principal axes; never overestimates far away).
  float distance(const Eigen::Vector3f& restPoint) const;
  // A sphere (rest space) containing the primitive, and a factor s such that
  // distance(p) ≥ s · (|p − sphere center| − sphere radius) outside it.
  Eigen::Vector3f boundCenter() const;
  float boundRadius() const;
  float boundSlope() const;
};

class Humanoid {
 public:
  // The standard figure: 1.75 tall, standing on y = 0, facing +z.
  Humanoid();

  const Skeleton& skeleton() const { return skeleton_; }
  const std::vector<Primitive>& primitives() const { return primitives_; }
  // Width of the smooth-minimum blend between primitives.
  float blendRadius() const { return blend_; }
  // Decay length of the bone weights with the distance to a bone's primitives.
  float weightFalloff() const { return falloff_; }

 private:
  Skeleton skeleton_;
  std::vector<Primitive> primitives_;
  float blend_ = 0.02f;
  float falloff_ = 0.003f;
};

// The body in one pose, prepared for many evaluations (thread-safe const methods).
class PosedHumanoid {
 public:
  PosedHumanoid(const Humanoid& body, const Pose& pose);

  const Humanoid& body() const { return *body_; }
  const Pose& pose() const { return pose_; }

  // Signed distance of the blended body at a posed-space point, negative inside.
  float signedDistance(const Eigen::Vector3f& p) const;
  // Axis-aligned box (posed space) containing the body.
  void bounds(Eigen::Vector3f& lo, Eigen::Vector3f& hi) const;
  // Bone weights at a posed-space point, summing to 1: the bone with the nearest primitive
  // shares weight with its parent and children only (never with a part it merely touches,
  // like a hand on the belly), each decaying with its distance beyond the nearest.
  // `weights` gets one entry per bone.
  void boneWeights(const Eigen::Vector3f& p, std::vector<float>& weights) const;
  // Distance from p to each bone's nearest primitive (+∞ for bones without primitives).
  void boneDistances(const Eigen::Vector3f& p, std::vector<float>& distances) const;

 private:
  struct Prepared {
    Eigen::Matrix3f toRestRotation;  // R_bᵀ
    Eigen::Vector3f toRestTranslation;
    Eigen::Vector3f boundCenter;  // posed
    float boundRadius, boundSlope;
  };
  const Humanoid* body_;
  Pose pose_;
  std::vector<Prepared> prepared_;
};

// Polynomial smooth minimum of width k: equals min(a, b) when |a − b| ≥ k.
inline float smoothMin(float a, float b, float k) {
  const float d = a > b ? a - b : b - a;
  const float m = a < b ? a : b;
  if (d >= k) return m;
  const float h = (k - d) / k;
  return m - h * h * k * 0.25f;
}

}  // namespace tvm::synth
