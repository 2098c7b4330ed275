#pragma once
// Relaxing a seam between two segments' trackings (after center_matching.h has put the
// second in the first's order): the two samplings of the same volume differ by up to a
// fraction of a center spacing, so switching from one to the other would make every center
// jump by that offset in one frame. Instead each center crosses over linearly from segment
// k's trajectory to segment k + 1's over a window around the overlap (beyond the overlap, a
// trajectory is carried on with the other's motion plus the offset at the overlap's end), so
// the seam moves it by at most offset / (W + 1) a frame beyond its own motion (its seam
// jump), and the window is widened, per center, until that jump is within the center's
// normal frame-to-frame motion: the 95th percentile of its own steps away from the seam.
// The window reaches at most twice the overlap beyond it on each side (a carried offset does
// not turn with the body), so a nearly still center may keep a jump above its own p95: the
// figures count those.
#include <cstddef>
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm {

// One segment's tracked centers over the frames [first, first + frames.size()).
struct FrameSpan {
  size_t first = 0;
  const std::vector<Points>* frames = nullptr;
  size_t end() const { return first + frames->size(); }
  const Points& at(size_t f) const { return (*frames)[f - first]; }
};

// Distances in world units. A jump is what the seam adds to a center's own motion in one
// frame; a step is the center's whole move in one frame.
struct SeamFigures {
  size_t overlapFirst = 0, overlapEnd = 0;  // the frames both segments tracked
  double matchRms = 0;                      // RMS distance of matched centers over the overlap
  double normalP95 = 0;        // 95th percentile of all centers' steps away from the seam
  double normalMax = 0;        // the longest of those steps
  double switchJumpMax = 0;    // the largest jump at a plain switch (the whole offset)
  double switchJumpP95 = 0;    // its 95th percentile over centers
  double jumpMax = 0;          // the largest jump of any center, relaxed
  double jumpP95 = 0;          // its 95th percentile over centers
  double stepMax = 0;          // the longest step inside the relaxed windows
  double worstRatio = 0;       // max over centers of (jump / own normal p95)
  int centersAboveOwnP95 = 0;  // centers whose jump stays above their own p95 (window capped)
  int windowMedian = 0, windowMax = 0;    // frames added on each side of the overlap
  size_t windowFirst = 0, windowEnd = 0;  // frames any center's relaxation touched
};

// Writes the relaxed seam into `out` (one K × 3 entry per frame of the whole sequence; frames
// outside the windows are left as they are). `a` and `b` overlap on [b.first, a.end()); the
// windows stay inside [earliest, latest] (frames away from the neighbouring seams), and the
// normal motion is measured on a's steps before `earliest` and b's after `latest`.
SeamFigures relaxSeam(const FrameSpan& a, const FrameSpan& b, size_t earliest, size_t latest,
                      std::vector<Points>& out);

// The 95th percentile (nearest rank) of the values; 0 when there are none.
double percentile95(std::vector<double> values);

}  // namespace tvm
