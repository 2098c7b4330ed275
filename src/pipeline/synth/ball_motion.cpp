#include "pipeline/synth/ball_motion.h"

#include <Eigen/Geometry>
#include <cmath>

#include "pipeline/model/error.h"

namespace tvm::synth {

namespace {

RigidTransform compose(const RigidTransform& a, const RigidTransform& b) {  // a ∘ b
  return {a.rotation * b.rotation, a.rotation * b.translation + a.translation};
}

RigidTransform inverse(const RigidTransform& t) {
  const Eigen::Matrix3f r = t.rotation.transpose();
  return {r, -(r * t.translation)};
}

// Everything the motion needs, evaluated at any phase.
struct Dribble {
  const Humanoid& body;
  Clip clip;
  BallMotion m;
  int hand;
  Eigen::Vector3f attach;  // held center, rest space
  Eigen::Vector3f restCenter;

  // Held: the hand's transform after moving the rest ball onto the palm.
  RigidTransform held(double phase) const {
    const RigidTransform h = clipPose(body, clip, phase)[hand];
    return compose(h, RigidTransform{Eigen::Matrix3f::Identity(), attach - restCenter});
  }
  Eigen::Vector3f heldCenter(double phase) const {
    return apply(clipPose(body, clip, phase)[hand], attach);
  }

  // Free flight from release to capture: horizontally along a bow out from the palm
  // (straight from release to catch, plus m.bow · sin(π u) away from the palm), vertically a drop
  // from rest to the floor and an elastic rise to the catch height, where it stops: two parabolas
  // of one gravity g, meeting at the bounce.
  RigidTransform flying(double t) const {
    const double t0 = m.release, t1 = m.capture;
    const Eigen::Vector3d c0 = heldCenter(t0).cast<double>(), c1 = heldCenter(t1).cast<double>();
    const double r = m.radius, h0 = std::max(0.0, c0.y() - r), h1 = std::max(0.0, c1.y() - r);
    // Falling h takes √(2h/g): the bounce splits the flight in the ratio √h0 : √h1.
    const double roots = std::max(1e-9, std::sqrt(h0) + std::sqrt(h1));
    const double tb = t0 + (t1 - t0) * std::sqrt(h0) / roots;
    const double g = 2.0 * roots * roots / ((t1 - t0) * (t1 - t0));
    const double y =
        t <= tb ? c0.y() - 0.5 * g * (t - t0) * (t - t0) : c1.y() - 0.5 * g * (t1 - t) * (t1 - t);
    const double u = (t - t0) / (t1 - t0);
    // Away from the palm at release, horizontally; the palm's outside is ±x at rest.
    const RigidTransform h0Pose = clipPose(body, clip, t0)[hand];
    Eigen::Vector3d away =
        (h0Pose.rotation * Eigen::Vector3f(attach.x() < 0 ? -1.f : 1.f, 0, 0)).cast<double>();
    away.y() = 0;
    if (away.norm() > 1e-6) away.normalize();
    Eigen::Vector3d c = c0 + (c1 - c0) * u + m.bow * std::sin(3.14159265358979323846 * u) * away;
    c.y() = y;
    const double angle = 2 * 3.14159265358979323846 * m.spinTurns * u;
    const Eigen::Matrix3f spin =
        Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()).toRotationMatrix().cast<float>();
    RigidTransform out;
    out.rotation = spin * held(t0).rotation;
    out.translation = c.cast<float>() - out.rotation * restCenter;
    return out;
  }

  RigidTransform at(double t) const {
    if (t <= m.release) return held(t);
    if (t < m.capture) return flying(t);
    // Caught: it stays where the hand took it, moving with the hand from then on.
    const RigidTransform catchHand = clipPose(body, clip, m.capture)[hand];
    const RigidTransform h = clipPose(body, clip, t)[hand];
    return compose(compose(h, inverse(catchHand)), flying(m.capture));
  }
};

}  // namespace

const char* holdingHand(Clip clip) {
  return clip == Clip::Wave ? "hand_l" : "hand_r";
}

Eigen::Vector3f heldBallCenterRest(const Humanoid& body, const BallMotion& motion, int hand) {
  for (const Primitive& p : body.primitives())
    if (p.bone == hand && p.kind == Primitive::Kind::Ellipsoid) {
      // The palm's thin axis is x; its outside faces away from the body's middle (x = 0).
      const float out = p.center.x() < 0 ? -1.f : 1.f;
      return p.center + Eigen::Vector3f(out * (p.radii.x() + motion.radius - motion.sink), 0, 0);
    }
  throw Error("synth: the humanoid's " + body.skeleton().bone(hand).name +
              " has no ellipsoid to hold the ball");
}

Prop dribbledBall(const Humanoid& body, Clip clip, int frames, const BallMotion& motion) {
  if (!(motion.release > 0 && motion.release < motion.capture && motion.capture < 1))
    throw Error(
        "synth: the ball's release and capture phases must satisfy 0 < release < capture < 1");
  Prop prop;
  prop.radius = motion.radius;
  prop.hand = holdingHand(clip);
  const int hand = body.skeleton().require(prop.hand);
  const Dribble d{body,           clip, motion, hand, heldBallCenterRest(body, motion, hand),
                  prop.restCenter};
  for (int f = 0; f < frames; ++f) {
    const double t = frames > 1 ? double(f) / (frames - 1) : 0.0;
    prop.poses.push_back(d.at(t));
    prop.held.push_back(t <= motion.release || t >= motion.capture);
  }
  return prop;
}

}  // namespace tvm::synth
