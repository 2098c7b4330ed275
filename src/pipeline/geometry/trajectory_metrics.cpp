#include "pipeline/geometry/trajectory_metrics.h"

#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "pipeline/model/error.h"

namespace tvm {
namespace {

void checkShapes(const std::vector<Points>& frames) {
  for (size_t f = 1; f < frames.size(); ++f)
    if (frames[f].rows() != frames[0].rows())
      throw Error("quality: frame " + std::to_string(f) + " has " +
                  std::to_string(frames[f].rows()) + " centers, frame 0 has " +
                  std::to_string(frames[0].rows()));
}

// Nearest other trajectory of every center: (index, mean squared distance).
std::vector<std::pair<int, double>> nearestPairs(const std::vector<Points>& frames) {
  checkShapes(frames);
  const int K = frames.empty() ? 0 : static_cast<int>(frames[0].rows());
  std::vector<std::pair<int, double>> out(static_cast<size_t>(K), {-1, 0.0});
  if (K < 2) return out;
  const double F = static_cast<double>(frames.size());
  tbb::parallel_for(0, K, [&](int i) {
    double best = std::numeric_limits<double>::infinity();
    int bestJ = -1;
    for (int j = 0; j < K; ++j) {
      if (j == i) continue;
      double sum = 0;
      for (const Points& c : frames) {
        sum += (c.row(i).cast<double>() - c.row(j).cast<double>()).squaredNorm();
        if (sum >= best * F) break;  // cannot beat the best any more
      }
      if (sum < best * F) {
        best = sum / F;
        bestJ = j;
      }
    }
    out[i] = {bestJ, best};
  });
  return out;
}

}  // namespace

double pcaCompactness(const std::vector<Points>& frames, int components) {
  checkShapes(frames);
  if (frames.empty() || frames[0].rows() == 0) return 0.0;
  const Eigen::Index K = frames[0].rows(), D = 3 * static_cast<Eigen::Index>(frames.size());
  Eigen::MatrixXd X(K, D);
  for (size_t f = 0; f < frames.size(); ++f)
    X.middleCols(3 * static_cast<Eigen::Index>(f), 3) = frames[f].cast<double>();
  X.rowwise() -= X.colwise().mean();
  // The nonzero eigenvalues of XᵀX and XXᵀ agree: take the smaller Gram matrix.
  const Eigen::MatrixXd gram =
      D <= K ? Eigen::MatrixXd(X.transpose() * X) : Eigen::MatrixXd(X * X.transpose());
  const Eigen::VectorXd lambda =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(gram, Eigen::EigenvaluesOnly).eigenvalues();
  // Ascending order: the largest `components` are the last ones.
  double total = 0, rest = 0;
  const Eigen::Index keep = std::clamp<Eigen::Index>(components, 0, lambda.size());
  for (Eigen::Index k = 0; k < lambda.size(); ++k) {
    const double l = std::max(0.0, lambda[k]);
    total += l;
    if (k < lambda.size() - keep) rest += l;
  }
  return total > 0 ? 100.0 * rest / total : 0.0;
}

std::vector<double> nearestTrajectoryDistances(const std::vector<Points>& frames) {
  const auto pairs = nearestPairs(frames);
  std::vector<double> d;
  if (pairs.size() < 2) return d;
  d.reserve(pairs.size());
  for (const auto& p : pairs)
    d.push_back(std::sqrt(p.second));
  return d;
}

std::vector<int> nearestTrajectories(const std::vector<Points>& frames) {
  std::vector<int> j;
  for (const auto& p : nearestPairs(frames))
    j.push_back(p.first);
  return j;
}

double irregularity(const std::vector<double>& d) {
  if (d.empty()) return 0.0;
  double mean = 0;
  for (double v : d)
    mean += v;
  mean /= static_cast<double>(d.size());
  if (mean == 0) return 0.0;
  double var = 0;
  for (double v : d)
    var += (v - mean) * (v - mean);
  return std::sqrt(var / static_cast<double>(d.size())) / mean;
}

}  // namespace tvm
