#include "pipeline/segments/segment_stitching.h"

#include <algorithm>
#include <string>

#include "pipeline/geometry/kabsch.h"
#include "pipeline/geometry/point_index.h"
#include "pipeline/model/error.h"
#include "pipeline/segments/center_matching.h"

namespace tvm {

std::vector<RigidTransform> neighbourhoodTransforms(const Points& from, const Points& to,
                                                    int neighbours) {
  const PointIndex index(from);
  const int K = static_cast<int>(from.rows());
  std::vector<RigidTransform> out(static_cast<size_t>(K));
  std::vector<int32_t> rows(static_cast<size_t>(neighbours));
  std::vector<float> squared(static_cast<size_t>(neighbours));
  for (int i = 0; i < K; ++i) {
    const int found = index.nearest(from.row(i).data(), neighbours, rows.data(), squared.data());
    out[static_cast<size_t>(i)] =
        kabsch(from, to, std::span<const int>(rows.data(), static_cast<size_t>(found)));
  }
  return out;
}

namespace {

void checkTiling(const std::vector<SegmentTracking>& segments) {
  if (segments.empty()) throw Error("stitch: no segments");
  for (size_t k = 0; k < segments.size(); ++k) {
    const SegmentTracking& s = segments[k];
    const std::string name = "stitch: segment " + std::to_string(k);
    if (s.centers.size() != s.range.size() || s.transforms.size() != s.range.size())
      throw Error(name + " has " + std::to_string(s.centers.size()) + " frames of centers, " +
                  "expected " + std::to_string(s.range.size()));
    if (s.centers.front().rows() != segments.front().centers.front().rows())
      throw Error(name + " has " + std::to_string(s.centers.front().rows()) + " centers, " +
                  "segment 0 " + std::to_string(segments.front().centers.front().rows()));
    if (k == 0 ? s.range.first != 0
               : !(segments[k - 1].range.first < s.range.first &&
                   s.range.first < segments[k - 1].range.end &&
                   segments[k - 1].range.end <= s.range.end))
      throw Error(name + " (frames " + std::to_string(s.range.first) + "–" +
                  std::to_string(s.range.end) + ") does not overlap the one before as planned");
  }
}

// A segment's centers and transforms in another order: row i becomes the segment's row
// order[i].
SegmentTracking reordered(const SegmentTracking& s, const std::vector<int>& order) {
  SegmentTracking out;
  out.range = s.range;
  for (size_t f = 0; f < s.centers.size(); ++f) {
    Points c(s.centers[f].rows(), 3);
    std::vector<RigidTransform> t(order.size());
    for (size_t i = 0; i < order.size(); ++i) {
      c.row(static_cast<Eigen::Index>(i)) = s.centers[f].row(order[i]);
      t[i] = s.transforms[f][static_cast<size_t>(order[i])];
    }
    out.centers.push_back(std::move(c));
    out.transforms.push_back(std::move(t));
  }
  return out;
}

}  // namespace

StitchedTracking stitchSegments(const std::vector<SegmentTracking>& segments) {
  checkTiling(segments);
  const size_t n = segments.back().range.end;
  const int K = static_cast<int>(segments.front().centers.front().rows());
  StitchedTracking out;
  out.centers.resize(n);
  out.transforms.resize(n);
  std::vector<SegmentTracking> ordered;
  std::vector<int> identity(static_cast<size_t>(K));
  for (int i = 0; i < K; ++i)
    identity[static_cast<size_t>(i)] = i;
  for (size_t k = 0; k < segments.size(); ++k) {
    std::vector<int> order = identity;
    if (k > 0) {
      const SegmentTracking& before = ordered.back();
      const size_t first = segments[k].range.first, end = before.range.end;
      const std::vector<Points> a(before.centers.begin() + long(first - before.range.first),
                                  before.centers.end());
      const std::vector<Points> b(segments[k].centers.begin(),
                                  segments[k].centers.begin() + long(end - first));
      order = matchCenters(a, b);
    }
    ordered.push_back(reordered(segments[k], order));
    out.order.push_back(std::move(order));
    // Until the next segment starts, this one's own tracking.
    const SegmentRange r = segments[k].range;
    const size_t until = k + 1 < segments.size() ? segments[k + 1].range.first : n;
    for (size_t f = r.first; f < until; ++f) {
      out.centers[f] = ordered.back().centers[f - r.first];
      out.transforms[f] = ordered.back().transforms[f - r.first];
    }
  }
  for (size_t k = 0; k + 1 < segments.size(); ++k) {
    const SegmentRange a = segments[k].range, b = segments[k + 1].range;
    // Windows reach at most halfway into each segment's own frames, clear of other seams.
    const size_t ownA = b.first - (k > 0 ? segments[k - 1].range.end : a.first);
    const size_t nextFirst = k + 2 < segments.size() ? segments[k + 2].range.first : b.end;
    const size_t ownB = nextFirst - a.end;
    const size_t earliest = b.first - std::max<size_t>(ownA / 2, 1) + 1;
    const size_t latest = a.end + std::max<size_t>(ownB / 2, 1) - 2;
    const FrameSpan spanA{a.first, &ordered[k].centers}, spanB{b.first, &ordered[k + 1].centers};
    SeamFigures fig = relaxSeam(spanA, spanB, std::max(earliest, a.first + 1),
                                std::min(latest, b.end - 2), out.centers);
    for (size_t f = fig.windowFirst; f <= fig.windowEnd && f < n; ++f)
      out.transforms[f] = neighbourhoodTransforms(out.centers[f - 1], out.centers[f]);
    out.seams.push_back(fig);
  }
  return out;
}

}  // namespace tvm
