#include "pipeline/quality/truth_drift.h"

#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "pipeline/geometry/kabsch.h"
#include "pipeline/model/error.h"
#include "pipeline/model/segment_crossing.h"

namespace tvm {
namespace {

// Vertex adjacency from the triangles (each vertex's neighbours, sorted, unique).
std::vector<std::vector<int>> adjacency(const Mesh& mesh) {
  std::vector<std::vector<int>> next(static_cast<size_t>(mesh.vertices.rows()));
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
    for (int c = 0; c < 3; ++c) {
      const int a = mesh.triangles(t, c), b = mesh.triangles(t, (c + 1) % 3);
      next[a].push_back(b);
      next[b].push_back(a);
    }
  for (auto& n : next) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  return next;
}

// The vertices within `rings` edges of `seed` (breadth first), the seed first.
std::vector<int> ringsAround(const std::vector<std::vector<int>>& next, int seed, int rings) {
  std::vector<int> found{seed};
  size_t begin = 0;
  for (int r = 0; r < rings; ++r) {
    const size_t end = found.size();
    for (size_t k = begin; k < end; ++k)
      for (int n : next[found[k]])
        if (std::find(found.begin(), found.end(), n) == found.end()) found.push_back(n);
    begin = end;
  }
  return found;
}

// Area-weighted vertex normals (outward for a consistently oriented closed surface).
Points vertexNormals(const Mesh& mesh) {
  Points normals = Points::Zero(mesh.vertices.rows(), 3);
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const Eigen::RowVector3f a = mesh.vertices.row(mesh.triangles(t, 0)),
                             b = mesh.vertices.row(mesh.triangles(t, 1)),
                             c = mesh.vertices.row(mesh.triangles(t, 2));
    const Eigen::RowVector3f n = (b - a).cross(c - a);
    for (int k = 0; k < 3; ++k)
      normals.row(mesh.triangles(t, k)) += n;
  }
  return normals;
}

// The nearest vertex of p's own part: seen from p (the segment crosses no triangle) and
// facing away from it (p behind the surface there). The plain nearest vertex can lie across
// a contact — a hand resting on, or sunk into, a hip — and would carry p with the hand.
int nearestOwnVertex(const Mesh& surface, const Points& normals, const Eigen::RowVector3f& p) {
  const Eigen::VectorXf d = (surface.vertices.rowwise() - p).rowwise().squaredNorm();
  std::vector<int> order(static_cast<size_t>(d.size()));
  for (size_t v = 0; v < order.size(); ++v)
    order[v] = static_cast<int>(v);
  const size_t candidates = std::min<size_t>(order.size(), 64);
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(candidates),
                    order.end(),
                    [&](int a, int b) { return d[a] < d[b] || (d[a] == d[b] && a < b); });
  const Eigen::Vector3d from = p.transpose().cast<double>();
  for (size_t k = 0; k < candidates; ++k) {
    const int v = order[k];
    const Eigen::Vector3d to = surface.vertices.row(v).transpose().cast<double>();
    if (normals.row(v).cast<double>().dot((to - from).transpose()) <= 0) continue;
    if (!segmentCrossesSurface(surface.vertices, surface.triangles, from, to)) return v;
  }
  return order.empty() ? 0 : order.front();
}

}  // namespace

std::vector<Points> carryBySurface(const Points& firstCenters, const std::vector<Mesh>& surfaces,
                                   int rings) {
  if (surfaces.empty()) return {};
  const Mesh& rest = surfaces.front();
  for (size_t f = 0; f < surfaces.size(); ++f)
    if (surfaces[f].vertices.rows() != rest.vertices.rows())
      throw Error("truth surface: frame " + std::to_string(f) + " has " +
                  std::to_string(surfaces[f].vertices.rows()) + " vertices, frame 0 has " +
                  std::to_string(rest.vertices.rows()) + " (expected one vertex layout)");
  const auto next = adjacency(rest);
  const Points normals = vertexNormals(rest);
  const Eigen::Index K = firstCenters.rows();
  std::vector<std::vector<int>> patch(static_cast<size_t>(K));
  tbb::parallel_for(Eigen::Index(0), K, [&](Eigen::Index i) {
    patch[i] = ringsAround(next, nearestOwnVertex(rest, normals, firstCenters.row(i)), rings);
  });
  std::vector<Points> truth(surfaces.size(), Points(K, 3));
  tbb::parallel_for(size_t(0), surfaces.size(), [&](size_t f) {
    for (Eigen::Index i = 0; i < K; ++i) {
      const RigidTransform m = kabsch(rest.vertices, surfaces[f].vertices, patch[i]);
      truth[f].row(i) = (m.rotation * firstCenters.row(i).transpose() + m.translation).transpose();
    }
  });
  return truth;
}

TruthDrift measureTruthDrift(const std::vector<Points>& tracked, const std::vector<Points>& truth) {
  if (tracked.size() != truth.size())
    throw Error("truth drift: " + std::to_string(tracked.size()) + " tracked frames, " +
                std::to_string(truth.size()) + " truth frames");
  TruthDrift d;
  const Eigen::Index K = tracked.empty() ? 0 : tracked.front().rows();
  d.centerWorst.assign(static_cast<size_t>(K), 0.0);
  for (size_t f = 0; f < tracked.size(); ++f) {
    if (tracked[f].rows() != K || truth[f].rows() != K)
      throw Error("truth drift: frame " + std::to_string(f) + " has " +
                  std::to_string(tracked[f].rows()) + " tracked and " +
                  std::to_string(truth[f].rows()) + " true centers, expected " + std::to_string(K));
    double sum = 0, worst = 0;
    for (Eigen::Index i = 0; i < K; ++i) {
      const double e = (tracked[f].row(i) - truth[f].row(i)).cast<double>().norm();
      sum += e * e;
      worst = std::max(worst, e);
      d.centerWorst[i] = std::max(d.centerWorst[i], e);
    }
    d.rms.push_back(K > 0 ? std::sqrt(sum / static_cast<double>(K)) : 0.0);
    d.worst.push_back(worst);
    if (d.rms.back() > d.maxRms) d.maxRms = d.rms.back(), d.worstFrame = static_cast<int>(f);
  }
  return d;
}

LoopClosure loopClosure(const Points& first, const Points& last) {
  LoopClosure c;
  if (first.rows() != last.rows())
    throw Error("loop closure: " + std::to_string(first.rows()) + " centers in the first frame, " +
                std::to_string(last.rows()) + " in the last");
  if (first.rows() == 0) return c;
  const Eigen::ArrayXd e = (last - first).cast<double>().rowwise().norm().array();
  c.rms = std::sqrt(e.square().mean());
  c.worst = e.maxCoeff();
  return c;
}

}  // namespace tvm
