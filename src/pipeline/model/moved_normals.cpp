#include "pipeline/model/moved_normals.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstring>
#include <unordered_map>
#include <vector>

namespace tvm {

namespace {

Eigen::Vector3d crossOf(const Points& points, const Triangles& triangles, Eigen::Index t) {
  const Eigen::Vector3d a = points.row(triangles(t, 0)).transpose().cast<double>();
  const Eigen::Vector3d b = points.row(triangles(t, 1)).transpose().cast<double>();
  const Eigen::Vector3d c = points.row(triangles(t, 2)).transpose().cast<double>();
  return (b - a).cross(c - a);
}

// One (vertex, original normal) pair of moved corners and its sums over their triangles.
struct Pair {
  int32_t normal = 0;
  Eigen::Vector3d after = Eigen::Vector3d::Zero();
  Eigen::Vector3d before = Eigen::Vector3d::Zero();
};

// The moved corners grouped into pairs, and how many corners use each normal.
struct Pairs {
  std::vector<Pair> pairs;                 // in the order their first corner comes
  std::vector<int32_t> cornerPair;         // 3 per triangle, −1: not a moved corner
  std::vector<int32_t> users, movedUsers;  // per normal
};

Pairs pairMovedCorners(const SurfaceAttributes& attributes, const std::vector<char>& moved,
                       const Points& before, const Points& after, const Triangles& triangles) {
  const Triangles& corners = attributes.normalCorners;
  Pairs p;
  p.cornerPair.assign(static_cast<size_t>(triangles.size()), -1);
  p.users.assign(static_cast<size_t>(attributes.normals.rows()), 0);
  p.movedUsers = p.users;
  std::unordered_map<uint64_t, int32_t> pairOf;
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    bool crossed = false;
    Eigen::Vector3d crossAfter = Eigen::Vector3d::Zero(), crossBefore = crossAfter;
    for (int k = 0; k < 3; ++k) {
      const int32_t n = corners(t, k);
      if (n < 0) continue;
      ++p.users[n];
      const int32_t v = triangles(t, k);
      if (!moved[v]) continue;
      ++p.movedUsers[n];
      const uint64_t key = (uint64_t(uint32_t(v)) << 32) | uint32_t(n);
      const auto [it, added] = pairOf.try_emplace(key, static_cast<int32_t>(p.pairs.size()));
      if (added) p.pairs.emplace_back().normal = n;
      if (!crossed) {
        crossAfter = crossOf(after, triangles, t);
        crossBefore = crossOf(before, triangles, t);
        crossed = true;
      }
      p.pairs[it->second].after += crossAfter;
      p.pairs[it->second].before += crossBefore;
      p.cornerPair[size_t(t) * 3 + k] = it->second;
    }
  }
  return p;
}

// The pair's new normal: its moved triangles' area-weighted mean, facing the way the file's
// normal faced the unmoved ones; the file's own when the moved triangles have no area.
Eigen::RowVector3f newNormal(const Pair& pair, const Points& normals) {
  const Eigen::RowVector3f original = normals.row(pair.normal);
  const double length = pair.after.norm();
  if (!(length > 0.0)) return original;
  Eigen::Vector3d n = pair.after / length;
  if (pair.before.dot(original.transpose().cast<double>()) < 0.0) n = -n;
  return n.cast<float>().transpose();
}

}  // namespace

std::shared_ptr<const SurfaceAttributes> withMovedNormals(
    std::shared_ptr<const SurfaceAttributes> attributes, const Points& before, const Points& after,
    const Triangles& triangles) {
  if (!attributes || !attributes->hasNormals() || before.rows() != after.rows()) return attributes;
  std::vector<char> moved(static_cast<size_t>(after.rows()), 0);
  bool any = false;
  for (Eigen::Index v = 0; v < after.rows(); ++v) {
    moved[v] = std::memcmp(before.row(v).data(), after.row(v).data(), 3 * sizeof(float)) != 0;
    any |= moved[v] != 0;
  }
  if (!any) return attributes;
  const Pairs p = pairMovedCorners(*attributes, moved, before, after, triangles);
  if (p.pairs.empty()) return attributes;

  auto out = std::make_shared<SurfaceAttributes>(*attributes);
  const Eigen::Index existing = attributes->normals.rows();
  // Where each pair's normal goes: where a pair of the same original normal put a new one
  // equal to its own within float noise (a flat-shaded face moved rigidly: its corners keep
  // sharing one normal), else over the old one when no unmoved corner uses it, else appended.
  std::vector<int32_t> target(p.pairs.size());
  std::vector<char> claimed(static_cast<size_t>(existing), 0);
  std::unordered_map<int32_t, std::vector<int32_t>> placed;  // per original normal, ≤ 4
  std::vector<Eigen::RowVector3f> appended;
  const auto valueAt = [&](int32_t index) -> Eigen::RowVector3f {
    return index < existing ? out->normals.row(index) : appended[size_t(index - existing)];
  };
  for (size_t i = 0; i < p.pairs.size(); ++i) {
    const int32_t n = p.pairs[i].normal;
    const Eigen::RowVector3f value = newNormal(p.pairs[i], attributes->normals);
    std::vector<int32_t>& same = placed[n];
    const auto match = std::find_if(same.begin(), same.end(), [&](int32_t index) {
      return (valueAt(index) - value).cwiseAbs().maxCoeff() <= 1e-6f;
    });
    if (match != same.end()) {
      target[i] = *match;
      continue;
    }
    if (p.movedUsers[n] == p.users[n] && !claimed[n]) {
      claimed[n] = 1;
      target[i] = n;
      out->normals.row(n) = value;
    } else {
      target[i] = static_cast<int32_t>(existing + static_cast<Eigen::Index>(appended.size()));
      appended.push_back(value);
    }
    if (same.size() < 4) same.push_back(target[i]);
  }
  out->normals.conservativeResize(existing + static_cast<Eigen::Index>(appended.size()), 3);
  for (size_t i = 0; i < appended.size(); ++i)
    out->normals.row(existing + static_cast<Eigen::Index>(i)) = appended[i];
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k)
      if (const int32_t pair = p.cornerPair[size_t(t) * 3 + k]; pair >= 0)
        out->normalCorners(t, k) = target[pair];
  return out;
}

}  // namespace tvm
