#include "pipeline/synth/humanoid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tvm::synth {

float Primitive::distance(const Eigen::Vector3f& p) const {
  if (kind == Kind::Capsule) {
    const Eigen::Vector3f ba = b - a, pa = p - a;
    const float h = std::clamp(pa.dot(ba) / ba.squaredNorm(), 0.f, 1.f);
    return (pa - ba * h).norm() - (ra + (rb - ra) * h);
  }
  // The usual ellipsoid approximation k0 (k0 − 1) / k1 (exact on the principal axes).
  const Eigen::Vector3f q = p - center;
  const float k0 = q.cwiseQuotient(radii).norm();
  const float k1 = q.cwiseQuotient(radii.cwiseProduct(radii)).norm();
  if (k1 < 1e-12f) return -radii.minCoeff();
  return k0 * (k0 - 1.f) / k1;
}

Eigen::Vector3f Primitive::boundCenter() const {
  return kind == Kind::Capsule ? Eigen::Vector3f(0.5f * (a + b)) : center;
}

float Primitive::boundRadius() const {
  if (kind == Kind::Capsule) return 0.5f * (b - a).norm() + std::max(ra, rb);
  return radii.maxCoeff();
}

float Primitive::boundSlope() const {
  // Outside the bounding sphere the ellipsoid approximation grows at least with slope
  // r_min / r_max; the capsule distance is a true distance bound (slope 1).
  return kind == Kind::Capsule ? 1.f : radii.minCoeff() / radii.maxCoeff();
}

Humanoid::Humanoid() : skeleton_(Skeleton::humanoid()) {
  const Skeleton& s = skeleton_;
  auto capsule = [&](const char* bone, Eigen::Vector3f a, Eigen::Vector3f b, float ra, float rb) {
    Primitive p;
    p.kind = Primitive::Kind::Capsule;
    p.bone = s.require(bone);
    p.a = a, p.b = b, p.ra = ra, p.rb = rb;
    primitives_.push_back(p);
  };
  auto ellipsoid = [&](const char* bone, Eigen::Vector3f c, Eigen::Vector3f r) {
    Primitive p;
    p.kind = Primitive::Kind::Ellipsoid;
    p.bone = s.require(bone);
    p.center = c, p.radii = r;
    primitives_.push_back(p);
  };
  ellipsoid("pelvis", {0.f, 0.96f, 0.f}, {0.165f, 0.11f, 0.115f});
  ellipsoid("spine", {0.f, 1.14f, 0.005f}, {0.145f, 0.13f, 0.105f});  // belly
  ellipsoid("spine", {0.f, 1.30f, 0.f}, {0.17f, 0.14f, 0.115f});      // chest
  capsule("spine", {-0.18f, 1.38f, -0.005f}, {0.18f, 1.38f, -0.005f}, 0.055f, 0.055f);
  capsule("neck", {0.f, 1.38f, 0.f}, {0.f, 1.54f, 0.01f}, 0.05f, 0.05f);
  ellipsoid("head", {0.f, 1.635f, 0.015f}, {0.085f, 0.11f, 0.10f});
  for (const char* side : {"_l", "_r"}) {
    const std::string sfx = side;
    auto bone = [&](const char* name) -> const Bone& { return s.bone(s.require(name + sfx)); };
    auto name = [&](const char* n) { return std::string(n) + sfx; };
    capsule(name("upperarm").c_str(), bone("upperarm").joint, bone("upperarm").tail, 0.052f,
            0.042f);
    capsule(name("forearm").c_str(), bone("forearm").joint, bone("forearm").tail, 0.04f, 0.031f);
    const Bone& hand = bone("hand");
    ellipsoid(name("hand").c_str(), 0.5f * (hand.joint + hand.tail), {0.022f, 0.085f, 0.045f});
    capsule(name("thigh").c_str(), bone("thigh").joint, bone("thigh").tail, 0.08f, 0.055f);
    capsule(name("shin").c_str(), bone("shin").joint, bone("shin").tail, 0.053f, 0.038f);
    const float x = bone("foot").joint.x();
    ellipsoid(name("foot").c_str(), {x, 0.045f, 0.06f}, {0.045f, 0.045f, 0.125f});
  }
}

PosedHumanoid::PosedHumanoid(const Humanoid& body, const Pose& pose) : body_(&body), pose_(pose) {
  for (const Primitive& p : body.primitives()) {
    const RigidTransform& t = pose[p.bone];
    Prepared q;
    q.toRestRotation = t.rotation.transpose();
    q.toRestTranslation = -(q.toRestRotation * t.translation);
    q.boundCenter = apply(t, p.boundCenter());
    q.boundRadius = p.boundRadius();
    q.boundSlope = p.boundSlope();
    prepared_.push_back(q);
  }
}

float PosedHumanoid::signedDistance(const Eigen::Vector3f& p) const {
  const std::vector<Primitive>& prims = body_->primitives();
  const float k = body_->blendRadius();
  float d = std::numeric_limits<float>::infinity();
  for (size_t i = 0; i < prims.size(); ++i) {
    const Prepared& q = prepared_[i];
    // Skip primitives too far to change the blend: exact, since smoothMin(d, x) = d when
    // x ≥ d + k, and x is bounded below by the bounding sphere.
    const float s = (p - q.boundCenter).norm() - q.boundRadius;
    if (s > 0 && q.boundSlope * s >= d + k) continue;
    const float x = prims[i].distance(q.toRestRotation * p + q.toRestTranslation);
    d = std::isinf(d) ? x : smoothMin(d, x, k);
  }
  return d;
}

void PosedHumanoid::bounds(Eigen::Vector3f& lo, Eigen::Vector3f& hi) const {
  lo.setConstant(std::numeric_limits<float>::max());
  hi.setConstant(std::numeric_limits<float>::lowest());
  for (const Prepared& q : prepared_) {
    const Eigen::Vector3f r = Eigen::Vector3f::Constant(q.boundRadius);
    lo = lo.cwiseMin(q.boundCenter - r);
    hi = hi.cwiseMax(q.boundCenter + r);
  }
}

void PosedHumanoid::boneDistances(const Eigen::Vector3f& p, std::vector<float>& dist) const {
  const std::vector<Primitive>& prims = body_->primitives();
  dist.assign(body_->skeleton().boneCount(), std::numeric_limits<float>::infinity());
  for (size_t i = 0; i < prims.size(); ++i) {
    const Prepared& q = prepared_[i];
    const float x = prims[i].distance(q.toRestRotation * p + q.toRestTranslation);
    dist[prims[i].bone] = std::min(dist[prims[i].bone], x);
  }
}

void PosedHumanoid::boneWeights(const Eigen::Vector3f& p, std::vector<float>& weights) const {
  const Skeleton& skeleton = body_->skeleton();
  std::vector<float> dist;
  boneDistances(p, dist);
  const int primary = static_cast<int>(std::min_element(dist.begin(), dist.end()) - dist.begin());
  weights.assign(dist.size(), 0.f);
  // Compact cubic falloff: a bone more than `support` farther than the nearest one gets
  // nothing, so limbs stay rigid away from their joints.
  const float support = 3.f * body_->weightFalloff();
  auto weight = [&](int bone) {
    const float t = 1.f - (dist[bone] - dist[primary]) / support;
    weights[bone] = t > 0 ? t * t * t : 0.f;
  };
  weight(primary);
  if (skeleton.bone(primary).parent >= 0) weight(skeleton.bone(primary).parent);
  for (int child : skeleton.children(primary))
    weight(child);
  float sum = 0;
  for (float w : weights)
    sum += w;
  for (float& w : weights)
    w /= sum;
}

}  // namespace tvm::synth
