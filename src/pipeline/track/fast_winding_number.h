#pragma once
// Fast generalized winding number (Barill et al. 2018, "Fast Winding Numbers for Soups and
// Clouds"): a bounding-volume tree over the triangles; a cluster farther than β times its
// radius is replaced by its dipole (the area-weighted normal at the area-weighted centroid),
// closer ones are opened, leaves are summed exactly. Cost ~O(log #F) per query.
#include <Eigen/Core>
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm {

class FastWindingNumber {
 public:
  // The mesh is copied (as double triangles), so it need not outlive this object.
  explicit FastWindingNumber(const Mesh& mesh, double beta = 2.0);

  // Thread-safe.
  double operator()(const Eigen::Vector3d& q) const;
  double beta() const { return beta_; }

  // w at q, and a bound on |w(x) − w(q)| over the ball of `radius` about q from
  // |∇Ω_t| ≤ 2 area_t / dist³ (w is harmonic off the surface): infinite when a triangle may
  // reach into the ball. Thread-safe.
  struct BallEstimate {
    double value = 0;
    double variation = 0;
  };
  BallEstimate overBall(const Eigen::Vector3d& q, double radius) const;
  bool empty() const { return nodes_.empty(); }

 private:
  struct Node {
    Eigen::Vector3d center;    // area-weighted centroid
    Eigen::Vector3d normal;    // Σ area · unit normal (= ½ Σ cross products)
    Eigen::Matrix3d second;    // Σ area · (x − center) nᵀ over the triangle centroids
    double radius = 0;         // farthest vertex from `center`
    double area = 0;           // Σ area
    int first = 0, count = 0;  // triangle range when a leaf
    int left = -1, right = -1;
  };
  int build(int first, int count);
  double farField(const Node& node, const Eigen::Vector3d& q, const Eigen::Vector3d& r,
                  double d) const;

  double beta_;
  std::vector<Eigen::Matrix3d> triangles_;  // rows: the three corners
  std::vector<Node> nodes_;
};

}  // namespace tvm
