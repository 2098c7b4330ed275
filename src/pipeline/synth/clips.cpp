#include "pipeline/synth/clips.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace tvm::synth {

namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Matrix3d rot(const Eigen::Vector3d& axis, double degrees) {
  return Eigen::AngleAxisd(degrees * kPi / 180.0, axis.normalized()).toRotationMatrix();
}
Eigen::Matrix3d rx(double d) {
  return rot(Eigen::Vector3d::UnitX(), d);
}
Eigen::Matrix3d ry(double d) {
  return rot(Eigen::Vector3d::UnitY(), d);
}
Eigen::Matrix3d rz(double d) {
  return rot(Eigen::Vector3d::UnitZ(), d);
}

double smoothstep(double a, double b, double x) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// Rise over [a, b], hold, fall over [c, d].
double envelope(double a, double b, double c, double d, double x) {
  return smoothstep(a, b, x) * (1.0 - smoothstep(c, d, x));
}

struct Rig {
  const Skeleton& s;
  std::vector<Eigen::Matrix3d> local;
  explicit Rig(const Skeleton& skeleton)
      : s(skeleton), local(skeleton.boneCount(), Eigen::Matrix3d::Identity()) {}
  Eigen::Matrix3d& operator[](const char* bone) { return local[s.require(bone)]; }
};

// Right-arm angles (degrees) that put the right hand's middle on the belly, found once by a
// coarse-to-fine grid search (deterministic, a few ms).
struct ArmAngles {
  double flex = 0, abduct = 0, twist = 0, elbow = 0;
};

Eigen::Matrix3d shoulder(const Skeleton& s, const ArmAngles& a, int upper) {
  const Eigen::Vector3d axis = (s.bone(upper).tail - s.bone(upper).joint).cast<double>();
  return rx(-a.flex) * rz(a.abduct) * rot(axis, a.twist);
}

Eigen::Vector3d handMiddle(const Skeleton& s, const ArmAngles& a) {
  const int upper = s.require("upperarm_r"), fore = s.require("forearm_r");
  const int hand = s.require("hand_r");
  auto about = [&](int bone, const Eigen::Matrix3d& r) {
    const Eigen::Vector3d j = s.bone(bone).joint.cast<double>();
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = r;
    t.translation() = j - r * j;
    return t;
  };
  const Eigen::Isometry3d t = about(upper, shoulder(s, a, upper)) * about(fore, rx(-a.elbow));
  return t * (0.5 * (s.bone(hand).joint + s.bone(hand).tail).cast<double>());
}

ArmAngles solveTouch(const Skeleton& s) {
  // The belly's front (see Humanoid) right of the navel, plus the hand's half thickness less
  // a little so the hand sinks in and the surfaces merge.
  const Eigen::Vector3d target(-0.05, 1.12, 0.120);
  auto cost = [&](const ArmAngles& a) {
    return (handMiddle(s, a) - target).squaredNorm() +
           1e-10 * (a.flex * a.flex + a.abduct * a.abduct + a.twist * a.twist + a.elbow * a.elbow);
  };
  ArmAngles best;
  double bestCost = std::numeric_limits<double>::max();
  for (double f = -20; f <= 100; f += 4)
    for (double ab = -40; ab <= 32; ab += 4)
      for (double tw = -110; tw <= 40; tw += 5)
        for (double e = 0; e <= 140; e += 4) {
          const ArmAngles a{f, ab, tw, e};
          const double c = cost(a);
          if (c < bestCost) bestCost = c, best = a;
        }
  const ArmAngles coarse = best;
  for (double f = -4; f <= 4; f += 0.5)
    for (double ab = -4; ab <= 4; ab += 0.5)
      for (double tw = -5; tw <= 5; tw += 0.5)
        for (double e = -4; e <= 4; e += 0.5) {
          const ArmAngles a{coarse.flex + f, coarse.abduct + ab, coarse.twist + tw,
                            coarse.elbow + e};
          const double c = cost(a);
          if (c < bestCost) bestCost = c, best = a;
        }
  return best;
}

}  // namespace

const EnumNames<Clip>& clipNames() {
  static constexpr EnumName<Clip> kNames[] = {{Clip::Idle, "idle"},
                                              {Clip::Squat, "squat"},
                                              {Clip::Wave, "wave"},
                                              {Clip::Walk, "walk"},
                                              {Clip::Touch, "touch"}};
  static constexpr EnumNames<Clip> kTable{"clip", kNames, {}};
  return kTable;
}

std::string_view clipName(Clip clip) {
  return clipNames().name(clip);
}

std::optional<Clip> parseClip(std::string_view name) {
  return clipNames().find(name);
}

float lowestPoint(const Humanoid& body, const Pose& pose) {
  float lowest = std::numeric_limits<float>::max();
  for (const Primitive& p : body.primitives()) {
    const RigidTransform& t = pose[p.bone];
    if (p.kind == Primitive::Kind::Capsule) {
      lowest = std::min(lowest, apply(t, p.a).y() - p.ra);
      lowest = std::min(lowest, apply(t, p.b).y() - p.rb);
    } else {
      // Support of the ellipsoid R·diag(r) in −y: √(Σ r_i² R_yi²).
      const Eigen::Vector3f row = t.rotation.row(1).transpose();
      lowest = std::min(lowest, apply(t, p.center).y() - row.cwiseProduct(p.radii).norm());
    }
  }
  return lowest;
}

Pose grounded(const Humanoid& body, const std::vector<Eigen::Matrix3d>& local,
              Eigen::Vector3d rootTranslation, bool pinFeet) {
  const Skeleton& s = body.skeleton();
  const Pose first = s.forwardKinematics(local, rootTranslation);
  rootTranslation.y() -= lowestPoint(body, first);
  if (pinFeet) {
    const int l = s.require("foot_l"), r = s.require("foot_r");
    const Eigen::Vector3f rest = 0.5f * (s.bone(l).joint + s.bone(r).joint);
    const Eigen::Vector3f posed =
        0.5f * (apply(first[l], s.bone(l).joint) + apply(first[r], s.bone(r).joint));
    rootTranslation.x() += rest.x() - posed.x();
    rootTranslation.z() += rest.z() - posed.z();
  }
  return s.forwardKinematics(local, rootTranslation);
}

Pose clipPose(const Humanoid& body, Clip clip, double t) {
  const Skeleton& s = body.skeleton();
  Rig rig(s);
  Eigen::Vector3d root = Eigen::Vector3d::Zero();
  bool pin = true;
  switch (clip) {
    case Clip::Idle: {
      const double b = std::sin(2 * kPi * 3 * t);  // three breaths
      const double sway = std::sin(2 * kPi * t);
      rig["spine"] = rx(1.5 * b) * rz(2.0 * sway);
      rig["neck"] = rx(-1.0 * b);
      rig["upperarm_l"] = rz(3 + 2 * b);
      rig["upperarm_r"] = rz(-3 - 2 * b);
      rig["forearm_l"] = rx(-8 - 3 * sway);
      rig["forearm_r"] = rx(-8 + 3 * sway);
      break;
    }
    case Clip::Squat: {
      const double d = 0.5 - 0.5 * std::cos(2 * kPi * 2 * t);  // depth: two reps
      const double hip = 60 * d, knee = 80 * d, tilt = 8 * d, lean = 10 * d;
      rig["pelvis"] = rx(tilt);
      for (const char* side : {"_l", "_r"}) {
        const std::string x = side;
        rig[("thigh" + x).c_str()] = rx(-(hip + tilt));
        rig[("shin" + x).c_str()] = rx(knee);
        rig[("foot" + x).c_str()] = rx(hip - knee);  // keeps the foot flat
        rig[("upperarm" + x).c_str()] = rx(-45 * d - tilt - lean);
        rig[("forearm" + x).c_str()] = rx(-10 * d);
      }
      rig["spine"] = rx(lean);
      rig["neck"] = rx(-0.6 * (lean + tilt));
      break;
    }
    case Clip::Wave: {
      const double up = envelope(0.0, 0.2, 0.8, 1.0, t);
      const double w = std::sin(2 * kPi * 3 * std::clamp((t - 0.2) / 0.6, 0.0, 1.0));
      rig["upperarm_r"] = rz(-95 * up);
      rig["forearm_r"] = rz(-(80 + 25 * w) * up);
      rig["hand_r"] = rz(-10 * w * up);
      rig["spine"] = rz(3 * up);
      rig["neck"] = ry(-15 * up);
      break;
    }
    case Clip::Walk: {
      const double cycles = 2, phi = 2 * kPi * cycles * t;
      pin = false;
      root.z() = 1.3 * cycles * t;
      const double sw = std::sin(phi);
      rig["pelvis"] = ry(5 * sw);
      rig["spine"] = ry(-7 * sw);
      for (int side = 0; side < 2; ++side) {
        const std::string x = side == 0 ? "_l" : "_r";
        const double sign = side == 0 ? 1 : -1;
        const double hip = 25 * sign * sw;
        const double c = std::max(0.0, std::cos(phi + (side == 0 ? 0 : kPi)));
        const double knee = 5 + 50 * c * c;
        rig[("thigh" + x).c_str()] = rx(-hip);
        rig[("shin" + x).c_str()] = rx(knee);
        rig[("foot" + x).c_str()] = rx(0.7 * (hip - knee));
        rig[("upperarm" + x).c_str()] = rx(20 * sign * sw);
        rig[("forearm" + x).c_str()] = rx(-20 - 10 * std::max(0.0, -sign * sw));
      }
      break;
    }
    case Clip::Touch: {
      static const ArmAngles reach = solveTouch(s);
      const double e = envelope(0.1, 0.4, 0.6, 0.9, t);
      const ArmAngles a{e * reach.flex, e * reach.abduct, e * reach.twist, e * reach.elbow};
      rig["upperarm_r"] = shoulder(s, a, s.require("upperarm_r"));
      rig["forearm_r"] = rx(-a.elbow);
      rig["neck"] = rx(12 * e) * ry(-10 * e);  // looks at the hand
      break;
    }
  }
  return grounded(body, rig.local, root, pin);
}

std::vector<Pose> clipPoses(const Humanoid& body, Clip clip, int frames) {
  std::vector<Pose> poses;
  poses.reserve(frames);
  for (int f = 0; f < frames; ++f)
    poses.push_back(clipPose(body, clip, frames > 1 ? double(f) / (frames - 1) : 0.0));
  return poses;
}

}  // namespace tvm::synth
