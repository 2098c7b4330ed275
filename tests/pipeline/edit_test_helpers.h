#pragma once
// Shared fixtures of the editing tests: the pent sequence (loaded once) and its known
// ground-truth motion, a rigid rotation about y by k · 360/49° at frame k.
#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <memory>
#include <random>

#include "pipeline/formats/sequence_loader.h"
#include "pipeline/model/sequence.h"
#include "support/test_paths.h"

namespace tvm::test {

// n points uniform in the cube [-scale, scale]³, the same for the same seed.
inline Points randomPoints(int n, unsigned seed, float scale = 1.0f) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-scale, scale);
  Points p(n, 3);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 3; ++j)
      p(i, j) = u(rng);
  return p;
}

inline const Sequence& pent() {
  static const std::unique_ptr<Sequence> seq =
      std::make_unique<Sequence>(loadSequence(sharedData() / "pent"));
  return *seq;
}

// pent with ideal tracking: frame k's centers are frame 0's moved by the known rotation, so
// a carried edit can be held to the ground truth alone (the shipped centers lag, see
// data/README.md).
inline Eigen::Matrix3f pentRotation(int frame);
inline const Sequence& pentPerfectlyTracked() {
  static const std::unique_ptr<Sequence> seq = [] {
    auto s = std::make_unique<Sequence>(pent());
    const Points& c0 = *s->frames[0].centers;
    for (int k = 1; k < s->frameCount(); ++k)
      s->frames[k].centers = Points((c0 * pentRotation(k).transpose()).eval());
    return s;
  }();
  return *seq;
}

// x' = x cos θ + z sin θ, z' = −x sin θ + z cos θ (data/README.md).
inline Eigen::Matrix3f pentRotation(int frame) {
  const double theta = frame * 2.0 * 3.14159265358979323846 / 49.0;
  return Eigen::AngleAxisf(static_cast<float>(theta), Eigen::Vector3f::UnitY()).toRotationMatrix();
}

// Angle in degrees between two vectors' projections onto the xz plane (about y).
inline double azimuthDegrees(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  const double pa = std::atan2(a.x(), a.z()), pb = std::atan2(b.x(), b.z());
  double d = (pb - pa) * 180.0 / 3.14159265358979323846;
  while (d > 180)
    d -= 360;
  while (d < -180)
    d += 360;
  return std::abs(d);
}

inline bool bitIdentical(const Points& a, const Points& b) {
  return a.rows() == b.rows() &&
         (a.size() == 0 || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}

}  // namespace tvm::test
