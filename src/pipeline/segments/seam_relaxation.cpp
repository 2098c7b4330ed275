#include "pipeline/segments/seam_relaxation.h"

#include <algorithm>
#include <cmath>

#include "pipeline/model/error.h"

namespace tvm {

double percentile95(std::vector<double> values) {
  if (values.empty()) return 0;
  const size_t rank = static_cast<size_t>(std::ceil(0.95 * static_cast<double>(values.size())));
  const size_t at = std::clamp<size_t>(rank, 1, values.size()) - 1;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(at), values.end());
  return values[at];
}

namespace {

using Vec = Eigen::Vector3f;

// One center's two trajectories around one seam, each extended across the other's side with
// the other's motion plus the offset where they last (first) agree in time.
struct CenterSeam {
  const FrameSpan& a;
  const FrameSpan& b;
  int i;

  Vec fromA(size_t f) const {
    if (f < a.end()) return a.at(f).row(i).transpose();
    const size_t last = a.end() - 1;
    return b.at(f).row(i).transpose() - (b.at(last).row(i) - a.at(last).row(i)).transpose();
  }
  Vec fromB(size_t f) const {
    if (f >= b.first) return b.at(f).row(i).transpose();
    return a.at(f).row(i).transpose() + (b.at(b.first).row(i) - a.at(b.first).row(i)).transpose();
  }
  // The crossing over [s, e]: a's trajectory at s − 1, b's at e + 1, linear in between.
  Vec blended(size_t f, size_t s, size_t e) const {
    if (f < s) return fromA(f);
    if (f > e) return fromB(f);
    const float w = static_cast<float>(f + 1 - s) / static_cast<float>(e - s + 2);
    return (1 - w) * fromA(f) + w * fromB(f);
  }
  double longestStep(size_t s, size_t e) const {
    double longest = 0;
    for (size_t f = s; f <= e + 1; ++f)
      longest = std::max<double>(longest, (blended(f, s, e) - blended(f - 1, s, e)).norm());
    return longest;
  }
};

std::vector<double> normalSteps(const FrameSpan& a, const FrameSpan& b, int i, size_t earliest,
                                size_t latest) {
  std::vector<double> steps;
  for (size_t f = a.first + 1; f < earliest; ++f)
    steps.push_back((a.at(f).row(i) - a.at(f - 1).row(i)).norm());
  for (size_t f = latest + 2; f < b.end(); ++f)
    steps.push_back((b.at(f).row(i) - b.at(f - 1).row(i)).norm());
  return steps;
}

}  // namespace

SeamFigures relaxSeam(const FrameSpan& a, const FrameSpan& b, size_t earliest, size_t latest,
                      std::vector<Points>& out) {
  if (!(a.first < b.first && b.first < a.end() && a.end() <= b.end() && earliest <= b.first &&
        latest + 1 >= a.end() && earliest > a.first && latest + 1 < b.end()))
    throw Error("stitch: the segments' frames do not overlap as a seam needs");
  const int K = static_cast<int>(a.at(a.first).rows());
  SeamFigures fig;
  fig.overlapFirst = b.first;
  fig.overlapEnd = a.end();
  fig.windowFirst = b.first;
  fig.windowEnd = a.end();
  // Beyond the overlap a trajectory is carried on with a fixed offset, which drifts off the
  // volume as the body turns: windows reach at most twice the overlap (and 4 frames) out.
  const size_t reach = std::max<size_t>(4, 2 * (a.end() - b.first));
  const size_t largest = std::min({b.first - earliest, latest + 1 - a.end(), reach});
  const double overlap = double(a.end() - b.first);

  std::vector<double> allNormal, switchJumps, seamJumps, windows;
  double squared = 0;
  for (int i = 0; i < K; ++i) {
    const CenterSeam seam{a, b, i};
    double offset = 0;  // the largest distance between the two trajectories
    for (size_t f = b.first; f < a.end(); ++f) {
      const double d = (a.at(f).row(i) - b.at(f).row(i)).norm();
      squared += d * d;
      offset = std::max(offset, d);
    }
    std::vector<double> steps = normalSteps(a, b, i, earliest, latest);
    allNormal.insert(allNormal.end(), steps.begin(), steps.end());
    const double ownP95 = percentile95(std::move(steps));
    // A plain switch jumps by the whole offset at once; crossing over W frames moves the
    // center by at most offset / (W + 1) a frame beyond its own motion (the jump). The
    // narrowest window whose jump is within the center's normal motion, else the widest.
    switchJumps.push_back((b.at(b.first).row(i) - a.at(b.first).row(i)).norm());
    size_t chosen = largest;
    if (ownP95 > 0) {
      const double needed = std::ceil((offset / ownP95 - 1.0 - overlap) / 2.0);
      chosen = static_cast<size_t>(std::clamp(needed, 0.0, double(largest)));
    }
    const size_t s = b.first - chosen, e = a.end() - 1 + chosen;
    const double jump = offset / double(e - s + 2);
    for (size_t f = s; f <= e; ++f)
      out[f].row(i) = seam.blended(f, s, e).transpose();
    fig.windowFirst = std::min(fig.windowFirst, s);
    fig.windowEnd = std::max(fig.windowEnd, e + 1);
    fig.stepMax = std::max(fig.stepMax, seam.longestStep(s, e));
    seamJumps.push_back(jump);
    windows.push_back(static_cast<double>(chosen));
    fig.jumpMax = std::max(fig.jumpMax, jump);
    if (jump > ownP95 * (1 + 1e-9)) ++fig.centersAboveOwnP95;
    if (ownP95 > 0) fig.worstRatio = std::max(fig.worstRatio, jump / ownP95);
  }
  fig.matchRms = std::sqrt(squared / (static_cast<double>(K) * double(a.end() - b.first)));
  fig.normalMax = allNormal.empty() ? 0 : *std::max_element(allNormal.begin(), allNormal.end());
  fig.normalP95 = percentile95(std::move(allNormal));
  fig.switchJumpMax = *std::max_element(switchJumps.begin(), switchJumps.end());
  fig.switchJumpP95 = percentile95(std::move(switchJumps));
  fig.jumpP95 = percentile95(seamJumps);
  fig.windowMax = static_cast<int>(*std::max_element(windows.begin(), windows.end()));
  std::nth_element(windows.begin(), windows.begin() + K / 2, windows.end());
  fig.windowMedian = static_cast<int>(windows[static_cast<size_t>(K / 2)]);
  return fig;
}

}  // namespace tvm
