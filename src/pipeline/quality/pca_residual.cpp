#include "pipeline/quality/pca_residual.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <string>

#include "pipeline/model/error.h"

namespace tvm {

namespace {

Eigen::MatrixXd trajectories(const std::vector<Points>& frames) {
  const Eigen::Index K = frames[0].rows(), D = 3 * static_cast<Eigen::Index>(frames.size());
  Eigen::MatrixXd X(K, D);
  for (size_t f = 0; f < frames.size(); ++f) {
    if (frames[f].rows() != K)
      throw Error("quality: frame " + std::to_string(f) + " has " +
                  std::to_string(frames[f].rows()) + " centers, frame 0 has " + std::to_string(K));
    X.middleCols(3 * static_cast<Eigen::Index>(f), 3) = frames[f].cast<double>();
  }
  X.rowwise() -= X.colwise().mean();
  return X;
}

// AᵀA in parallel over blocks of A's rows (lower and upper halves both filled).
Eigen::MatrixXd gramOfColumns(const Eigen::MatrixXd& A) {
  const Eigen::Index n = A.cols();
  Eigen::MatrixXd G = tbb::parallel_reduce(
      tbb::blocked_range<Eigen::Index>(0, A.rows(), 256),
      Eigen::MatrixXd(Eigen::MatrixXd::Zero(n, n)),
      [&](const tbb::blocked_range<Eigen::Index>& r, Eigen::MatrixXd sum) {
        sum.selfadjointView<Eigen::Lower>().rankUpdate(
            A.middleRows(r.begin(), r.end() - r.begin()).transpose());
        return sum;
      },
      [](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return Eigen::MatrixXd(a + b); });
  return G.selfadjointView<Eigen::Lower>();
}

// The m leading eigenvectors of the symmetric G (columns), by subspace iteration; empty when
// they did not converge.
Eigen::MatrixXd leadingBySubspaceIteration(const Eigen::MatrixXd& G, Eigen::Index m) {
  const Eigen::Index n = G.rows(), b = std::min<Eigen::Index>(n, m + 8);
  // A fixed start (no randomness: the same result on every run), mixed so that no
  // eigenvector is orthogonal to it by construction.
  Eigen::MatrixXd Q(n, b);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < b; ++j)
      Q(i, j) = std::sin(1.0 + 0.7 * static_cast<double>(i) * static_cast<double>(j + 1) +
                         0.3 * static_cast<double>(j));
  const double scale = std::max(G.diagonal().maxCoeff(), 1e-300);
  for (int iteration = 0; iteration < 400; ++iteration) {
    const Eigen::MatrixXd Y = G * Q;
    Q = Eigen::HouseholderQR<Eigen::MatrixXd>(Y).householderQ() * Eigen::MatrixXd::Identity(n, b);
    if (iteration % 4 != 3) continue;
    // Rayleigh–Ritz on the subspace, then the leading m pairs' residuals.
    const Eigen::MatrixXd GQ = G * Q;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> small(Q.transpose() * GQ);
    const Eigen::MatrixXd V = Q * small.eigenvectors().rightCols(m);
    const Eigen::VectorXd theta = small.eigenvalues().tail(m);
    const Eigen::MatrixXd R = GQ * small.eigenvectors().rightCols(m) - V * theta.asDiagonal();
    if (R.colwise().norm().maxCoeff() <= 1e-10 * std::max(theta.maxCoeff(), scale * 1e-12))
      return V;
    Q = Q * small.eigenvectors();  // Ritz vectors: faster convergence from here
  }
  return {};
}

Eigen::MatrixXd leadingByFullSolver(const Eigen::MatrixXd& G, Eigen::Index m) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> full(G);
  return full.eigenvectors().rightCols(m);
}

PcaResidual residualOf(const std::vector<Points>& frames, int components, bool fullOnly) {
  PcaResidual out;
  if (frames.empty() || frames[0].rows() == 0) return out;
  const Eigen::MatrixXd X = trajectories(frames);
  const Eigen::Index K = X.rows(), D = X.cols();
  const bool columns = D <= K;  // XᵀX is the smaller Gram matrix
  const Eigen::MatrixXd G = columns ? gramOfColumns(X) : gramOfColumns(X.transpose());
  const Eigen::Index m = std::clamp<Eigen::Index>(components, 0, G.rows());
  Eigen::MatrixXd residual = X;
  if (m > 0) {
    Eigen::MatrixXd V = fullOnly ? Eigen::MatrixXd() : leadingBySubspaceIteration(G, m);
    if (V.size() == 0) V = leadingByFullSolver(G, m);
    if (columns)
      residual.noalias() -= (X * V) * V.transpose();
    else
      residual.noalias() -= V * (V.transpose() * X);
  }
  out.energy = X.squaredNorm();
  out.residualEnergy = residual.squaredNorm();
  const size_t F = frames.size();
  out.distance.resize(F * static_cast<size_t>(K));
  for (size_t f = 0; f < F; ++f)
    for (Eigen::Index i = 0; i < K; ++i)
      out.distance[f * static_cast<size_t>(K) + static_cast<size_t>(i)] =
          static_cast<float>(residual.block(i, 3 * static_cast<Eigen::Index>(f), 1, 3).norm());
  return out;
}

}  // namespace

PcaResidual pcaResidual(const std::vector<Points>& frames, int components) {
  return residualOf(frames, components, false);
}

PcaResidual pcaResidualByFullEigensolver(const std::vector<Points>& frames, int components) {
  return residualOf(frames, components, true);
}

}  // namespace tvm
