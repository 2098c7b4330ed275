// The surface binding against brute-force nearest centers and the closed-form weights.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include "edit_test_helpers.h"
#include "enum_names_checks.h"
#include "pipeline/edit/surface_binding.h"

namespace tvm {
namespace {

using test::randomPoints;

// Indices of all centers sorted by distance to p (brute force), with the distances.
std::vector<std::pair<double, int>> sortedByDistance(const Points& centers, const float* p) {
  std::vector<std::pair<double, int>> d;
  for (int c = 0; c < centers.rows(); ++c) {
    double s = 0;
    for (int j = 0; j < 3; ++j)
      s += std::pow(double(centers(c, j)) - p[j], 2);
    d.push_back({std::sqrt(s), c});
  }
  std::sort(d.begin(), d.end());
  return d;
}

TEST(EditSurfaceBinding, PublishedWeightsMatchBruteForce) {
  const Points centers = randomPoints(200, 1);
  const Points vertices = randomPoints(300, 2, 1.2f);
  BindingSettings s;
  s.neighbors = 6;
  const SurfaceBinding b = bindSurface(vertices, centers, s);
  ASSERT_EQ(b.vertexCount(), 300);
  for (int v = 0; v < 300; ++v) {
    const auto d = sortedByDistance(centers, vertices.row(v).data());
    // w_i = 1 − d_i/d_k over the 6 nearest, normalised; the 6th is 0 and left out.
    double total = 0;
    for (int i = 0; i < 6; ++i)
      total += 1 - d[i].first / d[5].first;
    const auto ids = b.centersOf(v);
    const auto w = b.weightsOf(v);
    ASSERT_EQ(ids.size(), 5u);
    for (int i = 0; i < 5; ++i) {
      EXPECT_EQ(ids[i], d[i].second);
      EXPECT_NEAR(w[i], (1 - d[i].first / d[5].first) / total, 1e-5);
    }
  }
}

TEST(EditSurfaceBinding, SoftminWeightsMatchTheirClosedForm) {
  const Points centers = randomPoints(150, 3);
  const Points vertices = randomPoints(200, 4, 1.2f);
  BindingSettings s;
  s.weights = BindingWeights::Softmin;
  s.neighbors = 5;
  s.softminShape = 2.0f;
  const SurfaceBinding b = bindSurface(vertices, centers, s);
  for (int v = 0; v < 200; ++v) {
    const auto d = sortedByDistance(centers, vertices.row(v).data());
    const double tau = 2.0 * d[0].first;
    const double shift = std::exp(-d[5].first / tau);  // the 6th neighbour gets exactly 0
    double total = 0;
    for (int i = 0; i < 5; ++i)
      total += std::exp(-d[i].first / tau) - shift;
    const auto ids = b.centersOf(v);
    const auto w = b.weightsOf(v);
    ASSERT_EQ(ids.size(), 5u);
    for (int i = 0; i < 5; ++i) {
      EXPECT_EQ(ids[i], d[i].second);
      EXPECT_NEAR(w[i], (std::exp(-d[i].first / tau) - shift) / total, 1e-5);
    }
  }
}

TEST(EditSurfaceBinding, AutomaticNeighboursFollowTheLocalSpacing) {
  // Centers on a grid with spacing h: the reach d_1 + 0.75 h takes the nearest few centers,
  // more than one and far fewer than the maximum, whatever the grid's absolute scale.
  for (float h : {0.01f, 1.0f, 100.0f}) {
    Points centers(1000, 3);
    for (int i = 0; i < 1000; ++i)
      centers.row(i) << h * (i % 10), h * (i / 10 % 10), h * (i / 100);
    Points vertices(1, 3);
    vertices << 4.3f * h, 4.6f * h, 4.2f * h;
    BindingSettings s;
    s.neighbors = 0;
    const SurfaceBinding b = bindSurface(vertices, centers, s);
    const auto d = sortedByDistance(centers, vertices.row(0).data());
    size_t expected = 0;
    while (d[expected].first < d[0].first + 0.75 * h)
      ++expected;
    EXPECT_EQ(b.centersOf(0).size(), expected) << h;
    EXPECT_GT(expected, 4u);
    EXPECT_LT(expected, 32u);
  }
}

TEST(EditSurfaceBinding, InverseIndexListsExactlyTheBoundVertices) {
  const Points centers = randomPoints(50, 5);
  const Points vertices = randomPoints(400, 6);
  for (BindingWeights w : {BindingWeights::LinearDistance, BindingWeights::Softmin}) {
    BindingSettings s;
    s.weights = w;
    const SurfaceBinding b = bindSurface(vertices, centers, s);
    std::set<std::pair<int, int>> forward, inverse;
    for (int v = 0; v < 400; ++v) {
      float sum = 0;
      for (size_t i = 0; i < b.centersOf(v).size(); ++i) {
        forward.insert({b.centersOf(v)[i], v});
        sum += b.weightsOf(v)[i];
        EXPECT_GT(b.weightsOf(v)[i], 0.0f);
        if (i > 0) {
          EXPECT_LE(b.weightsOf(v)[i], b.weightsOf(v)[i - 1]);
        }
      }
      EXPECT_NEAR(sum, 1.0f, 1e-5f);
    }
    for (int c = 0; c < 50; ++c)
      for (int v : b.verticesOf(c))
        inverse.insert({c, v});
    EXPECT_EQ(forward, inverse);
  }
}

// Named by what they do; "published", the name before, still reads (old logs and presets).
TEST(EditSurfaceBinding, OneNamePerWeightingAndTheOldNameStillReads) {
  test::expectEnumNames(
      bindingWeightsNames(), "surface weights",
      {{BindingWeights::LinearDistance, "linear-distance"}, {BindingWeights::Softmin, "softmin"}},
      {{"published", BindingWeights::LinearDistance}});
  EXPECT_EQ(bindingWeightsFromString("published"), BindingWeights::LinearDistance);
}
}  // namespace
}  // namespace tvm
