#include "pipeline/track/fast_winding_number.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "pipeline/track/winding_number.h"

namespace tvm {
namespace {

constexpr int kLeafSize = 8;

}  // namespace

FastWindingNumber::FastWindingNumber(const Mesh& mesh, double beta) : beta_(beta) {
  triangles_.resize(static_cast<size_t>(mesh.triangles.rows()));
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
    for (int c = 0; c < 3; ++c)
      triangles_[t].row(c) = mesh.vertices.row(mesh.triangles(t, c)).cast<double>();
  if (!triangles_.empty()) {
    nodes_.reserve(2 * triangles_.size() / kLeafSize + 2);
    build(0, static_cast<int>(triangles_.size()));
  }
}

int FastWindingNumber::build(int first, int count) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Node node;
  node.first = first;
  node.count = count;
  // Moments: area-weighted centroid and normal sum, then the second-order term about it.
  double area = 0;
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  node.normal.setZero();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (int t = first; t < first + count; ++t) {
    const Eigen::Matrix3d& p = triangles_[t];
    const Eigen::Vector3d n2 = (p.row(1) - p.row(0)).cross(p.row(2) - p.row(0)).transpose();
    const double a = 0.5 * n2.norm();
    const Eigen::Vector3d centroid = p.colwise().mean().transpose();
    area += a;
    weighted += a * centroid;
    node.normal += 0.5 * n2;
    lo = lo.cwiseMin(centroid);
    hi = hi.cwiseMax(centroid);
  }
  node.area = area;
  node.center = area > 0 ? Eigen::Vector3d(weighted / area) : Eigen::Vector3d((lo + hi) / 2);
  node.second.setZero();
  for (int t = first; t < first + count; ++t) {
    const Eigen::Matrix3d& p = triangles_[t];
    const Eigen::Vector3d n2 = (p.row(1) - p.row(0)).cross(p.row(2) - p.row(0)).transpose();
    const Eigen::Vector3d centroid = p.colwise().mean().transpose();
    node.second += (centroid - node.center) * (0.5 * n2).transpose();
    for (int c = 0; c < 3; ++c)
      node.radius = std::max(node.radius, (p.row(c).transpose() - node.center).norm());
  }
  if (count > kLeafSize) {
    // Median split of the centroids along the longest axis of their box.
    int axis = 0;
    (hi - lo).maxCoeff(&axis);
    const auto centroidOf = [&](const Eigen::Matrix3d& p) { return p.col(axis).sum(); };
    const int half = count / 2;
    std::nth_element(triangles_.begin() + first, triangles_.begin() + first + half,
                     triangles_.begin() + first + count,
                     [&](const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
                       return centroidOf(a) < centroidOf(b);
                     });
    node.left = build(first, half);
    node.right = build(first + half, count - half);
  }
  nodes_[index] = node;
  return index;
}

double FastWindingNumber::farField(const Node& node, const Eigen::Vector3d&,
                                   const Eigen::Vector3d& r, double d) const {
  // Far field of (x − q)·n/|x − q|³ expanded about the centre to second order: the dipole
  // term plus the gradient term over the first moment of the normals.
  const double d3 = d * d * d;
  const Eigen::Vector3d rh = r / d;
  const Eigen::Matrix3d grad = (Eigen::Matrix3d::Identity() - 3.0 * rh * rh.transpose()) / d3;
  return node.normal.dot(r) / d3 + (grad * node.second).trace();
}

double FastWindingNumber::operator()(const Eigen::Vector3d& q) const {
  if (nodes_.empty()) return 0.0;
  double sum = 0.0;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    const Eigen::Vector3d r = node.center - q;
    const double d = r.norm();
    if (d > beta_ * node.radius) {
      sum += farField(node, q, r, d);
    } else if (node.left < 0) {
      for (int t = node.first; t < node.first + node.count; ++t) {
        const Eigen::Matrix3d& p = triangles_[t];
        sum += solidAngle(p.row(0).transpose(), p.row(1).transpose(), p.row(2).transpose(), q);
      }
    } else {
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }
  return sum / (4.0 * std::numbers::pi);
}

FastWindingNumber::BallEstimate FastWindingNumber::overBall(const Eigen::Vector3d& q,
                                                            double radius) const {
  BallEstimate estimate;
  if (nodes_.empty()) return estimate;
  // Σ 2 area / gap³ · radius, gap = the distance from the ball to the node's bounding sphere.
  const auto variation = [&](double area, double gap) {
    return gap > 0 ? 2.0 * area * radius / (gap * gap * gap) : INFINITY;
  };
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    const Eigen::Vector3d r = node.center - q;
    const double d = r.norm();
    const double gap = d - node.radius - radius;
    if (d > beta_ * node.radius && gap > node.radius) {
      estimate.value += farField(node, q, r, d);
      estimate.variation += variation(node.area, gap);
    } else if (node.left < 0) {
      for (int t = node.first; t < node.first + node.count; ++t) {
        const Eigen::Matrix3d& p = triangles_[t];
        estimate.value +=
            solidAngle(p.row(0).transpose(), p.row(1).transpose(), p.row(2).transpose(), q);
        const Eigen::Vector3d centroid = p.colwise().mean().transpose();
        double reach = 0;
        for (int c = 0; c < 3; ++c)
          reach = std::max(reach, (p.row(c).transpose() - centroid).norm());
        const double area = 0.5 * (p.row(1) - p.row(0)).cross(p.row(2) - p.row(0)).norm();
        estimate.variation += variation(area, (centroid - q).norm() - reach - radius);
      }
    } else {
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
    if (!std::isfinite(estimate.variation)) break;
  }
  estimate.value /= 4.0 * std::numbers::pi;
  estimate.variation /= 4.0 * std::numbers::pi;
  return estimate;
}

}  // namespace tvm
