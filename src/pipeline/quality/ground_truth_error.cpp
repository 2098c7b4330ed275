#include "pipeline/quality/ground_truth_error.h"

#include <algorithm>
#include <string>

#include "pipeline/model/error.h"

namespace tvm {

AffineMap toAffine(const RigidTransform& t) {
  return {t.rotation.cast<double>(), t.translation.cast<double>()};
}

double meanMapErrorSquared(const AffineMap& a, const AffineMap& b, const CellMoments& cell) {
  const Eigen::Matrix3d M = a.linear - b.linear;
  const Eigen::Vector3d d = a.offset - b.offset;
  // Rounding can take an exact zero a hair below it.
  return std::max(0.0, (M * cell.second * M.transpose()).trace() + 2.0 * d.dot(M * cell.mean) +
                           d.squaredNorm());
}

AffineMap groundTruthMotion(const synth::GroundTruth& truth, int frameA, int frameB,
                            const Eigen::Vector3f& p) {
  if (frameA == frameB) return {};
  std::vector<float> weights;
  truth.posed(frameA).boneWeights(p, weights);
  const synth::Pose& from = truth.pose(frameA);
  const synth::Pose& to = truth.pose(frameB);
  AffineMap map;
  map.linear.setZero();
  for (size_t bone = 0; bone < weights.size(); ++bone) {
    if (weights[bone] == 0.f) continue;
    // x ↦ R_to R_fromᵀ (x − t_from) + t_to.
    const Eigen::Matrix3d R =
        to[bone].rotation.cast<double>() * from[bone].rotation.cast<double>().transpose();
    map.linear += weights[bone] * R;
    map.offset += weights[bone] *
                  (to[bone].translation.cast<double>() - R * from[bone].translation.cast<double>());
  }
  return map;
}

std::vector<std::vector<double>> groundTruthSquaredErrors(const std::vector<Points>& frames,
                                                          const synth::GroundTruth& truth) {
  if (static_cast<int>(frames.size()) > truth.frameCount())
    throw Error("quality: the ground truth has " + std::to_string(truth.frameCount()) +
                " frames, the sequence " + std::to_string(frames.size()));
  std::vector<std::vector<double>> out(frames.size());
  for (size_t f = 0; f < frames.size(); ++f) {
    const Points expected = synth::mapPoints(truth, 0, static_cast<int>(f), frames[0]);
    out[f].resize(static_cast<size_t>(frames[f].rows()));
    for (Eigen::Index i = 0; i < frames[f].rows(); ++i)
      out[f][i] = (frames[f].row(i).cast<double>() - expected.row(i).cast<double>()).squaredNorm();
  }
  return out;
}

}  // namespace tvm
