// The paint tool's line-of-sight test (app/gui/center_visibility.h) at 200k triangles: the
// indexed test (SurfaceSegmentIndex, a vtkStaticCellLocator built once per shown frame)
// against the brute force over every triangle, which it replaced, measured in the same run.
// Lines of sight go from an eye outside a bumpy closed sphere to centers inside it (hidden:
// the brute force stops at the first crossing) and outside it (visible: it tests them all).
// Both give the same answers (checked here too); the ratio is printed at the end.
#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "app/gui/surface_segment_index.h"

namespace {

constexpr int kRings = 317, kSegments = 316;  // 2 + 316 × 316 vertices, 199 712 triangles

struct Mesh {
  tvm::Points vertices;
  tvm::Triangles triangles;
};

Mesh bumpySphere() {
  std::mt19937 random(3);
  std::uniform_real_distribution<float> bump(0.97f, 1.03f);
  Mesh mesh;
  const int count = 2 + (kRings - 1) * kSegments;
  mesh.vertices.resize(count, 3);
  mesh.vertices.row(0) << 0, 0, 1;
  for (int r = 1; r < kRings; ++r) {
    const float theta = std::numbers::pi_v<float> * static_cast<float>(r) / kRings;
    for (int s = 0; s < kSegments; ++s) {
      const float phi = 2.0f * std::numbers::pi_v<float> * static_cast<float>(s) / kSegments;
      mesh.vertices.row(1 + (r - 1) * kSegments + s) =
          bump(random) * Eigen::RowVector3f(std::sin(theta) * std::cos(phi),
                                            std::sin(theta) * std::sin(phi), std::cos(theta));
    }
  }
  mesh.vertices.row(count - 1) << 0, 0, -1;
  auto ring = [](int r, int s) { return 1 + (r - 1) * kSegments + (s % kSegments); };
  std::vector<Eigen::RowVector3i> faces;
  for (int s = 0; s < kSegments; ++s) {
    faces.emplace_back(0, ring(1, s), ring(1, s + 1));
    faces.emplace_back(count - 1, ring(kRings - 1, s + 1), ring(kRings - 1, s));
    for (int r = 1; r + 1 < kRings; ++r) {
      faces.emplace_back(ring(r, s), ring(r + 1, s), ring(r + 1, s + 1));
      faces.emplace_back(ring(r, s), ring(r + 1, s + 1), ring(r, s + 1));
    }
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f)
    mesh.triangles.row(static_cast<Eigen::Index>(f)) = faces[f];
  return mesh;
}

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

struct Segment {
  Eigen::Vector3d from, to;
};

}  // namespace

int main() {
  const Mesh mesh = bumpySphere();
  std::mt19937 random(11);
  std::normal_distribution<double> normal;
  auto direction = [&] {
    return Eigen::Vector3d(normal(random), normal(random), normal(random)).normalized();
  };
  // One eye (as in a stroke), centers inside (radius ≤ 0.9 < the surface's 0.97) and outside
  // (1.1 – 1.5) within ~66° of the eye's direction: there the nearest point of the line of
  // sight to the middle is the center itself (cos > 1.5 / |eye|), so it misses the surface.
  const Eigen::Vector3d eye(0, -4, 0.5);
  auto centers = [&](double low, double high, int count) {
    std::uniform_real_distribution<double> radius(low, high);
    std::vector<Segment> segments;
    while (static_cast<int>(segments.size()) < count) {
      const Eigen::Vector3d d = direction();
      if (d.dot(eye.normalized()) > 0.4) segments.push_back({eye, radius(random) * d});
    }
    return segments;
  };
  const std::vector<Segment> hidden = centers(0.0, 0.9, 200), shown = centers(1.1, 1.5, 200);

  auto start = std::chrono::steady_clock::now();
  const tvm::SurfaceSegmentIndex index(mesh.vertices, mesh.triangles);
  const double build = seconds(start);

  int mismatches = 0;
  auto measure = [&](const std::vector<Segment>& segments, bool expected, double& brute,
                     double& indexed) {
    start = std::chrono::steady_clock::now();
    std::vector<bool> answers;
    for (const Segment& s : segments)
      answers.push_back(tvm::segmentCrossesSurface(mesh.vertices, mesh.triangles, s.from, s.to));
    brute = seconds(start) / static_cast<double>(segments.size());
    constexpr int kRepeats = 20;
    start = std::chrono::steady_clock::now();
    for (int repeat = 0; repeat < kRepeats; ++repeat)
      for (size_t i = 0; i < segments.size(); ++i)
        mismatches += index.crosses(segments[i].from, segments[i].to) != answers[i];
    indexed = seconds(start) / static_cast<double>(segments.size() * kRepeats);
    for (const bool answer : answers)
      mismatches += answer != expected;
  };
  double bruteHidden = 0, indexedHidden = 0, bruteShown = 0, indexedShown = 0;
  measure(hidden, true, bruteHidden, indexedHidden);
  measure(shown, false, bruteShown, indexedShown);

  std::printf("occlusion, %lld triangles: index built in %.1f ms\n",
              static_cast<long long>(mesh.triangles.rows()), build * 1e3);
  std::printf("  hidden center:  brute force %8.1f us, indexed %6.2f us  (%.0fx faster)\n",
              bruteHidden * 1e6, indexedHidden * 1e6, bruteHidden / indexedHidden);
  std::printf("  visible center: brute force %8.1f us, indexed %6.2f us  (%.0fx faster)\n",
              bruteShown * 1e6, indexedShown * 1e6, bruteShown / indexedShown);
  std::printf("  answers differing from the brute force or the closed form: %d\n", mismatches);
  return mismatches == 0 ? 0 : 1;
}
