#include "pipeline/report/worst_frame_thumbnails.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "pipeline/report/thumbnail_render.h"

namespace tvm::qareport {

namespace {

std::string captionOf(int frame, const std::vector<int>& marked) {
  std::string caption = "frame " + std::to_string(frame) + ": " + std::to_string(marked.size()) +
                        " centers beyond the threshold marked";
  for (size_t k = 0; k < std::min<size_t>(marked.size(), 8); ++k)
    caption += (k == 0 ? " (" : ", ") + std::to_string(marked[k]);
  if (!marked.empty()) caption += marked.size() > 8 ? ", …)" : ")";
  return caption;
}

}  // namespace

std::vector<Thumbnail> worstFrameThumbnails(const Sequence& s, const CenterMetricsTable& table,
                                            const std::vector<FrameSummary>& frames,
                                            CenterMetric metric, double threshold, int count) {
  std::vector<int> beyond(frames.size(), 0), order(frames.size());
  for (size_t f = 0; f < order.size(); ++f) {
    order[f] = static_cast<int>(f);
    for (float v : table.frame(metric, static_cast<int>(f)))
      beyond[f] += std::abs(v) > threshold;
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return beyond[a] != beyond[b] ? beyond[a] > beyond[b]
                                  : frames[a][metric].max > frames[b][metric].max;
  });
  order.resize(std::min<size_t>(order.size(), static_cast<size_t>(std::max(0, count))));
  std::vector<const Points*> all;
  for (const Frame& f : s.frames)
    all.push_back(&f.vertices);
  const ThumbnailView view = viewOf(all);
  std::vector<Thumbnail> out;
  for (int f : order) {
    std::vector<int> marked;
    const auto values = table.frame(metric, f);
    for (int i = 0; i < table.centers(); ++i)
      if (std::abs(values[i]) > threshold) marked.push_back(i);
    const Mesh mesh{s.frames[f].vertices, s.frames[f].triangles};
    out.push_back({f, encodePng(renderThumbnail(mesh, *s.frames[f].centers, marked, view)),
                   captionOf(f, marked)});
  }
  return out;
}

}  // namespace tvm::qareport
