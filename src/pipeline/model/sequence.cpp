#include "pipeline/model/sequence.h"

#include <tbb/parallel_for.h>

#include <utility>
#include <vector>

#include "pipeline/model/error.h"

namespace tvm {

const EnumNames<CentersFormat>& centersFormatNames() {
  static constexpr EnumName<CentersFormat> kNames[] = {{CentersFormat::Bin, "bin"},
                                                       {CentersFormat::Xyz, "xyz"}};
  static constexpr EnumNames<CentersFormat> kTable{"centers format", kNames, {}};
  return kTable;
}

namespace {
std::string frameLabel(const Frame& frame, size_t index) {
  std::string label = "frame " + std::to_string(index);
  if (!frame.meshFileName.empty()) label += " (" + frame.meshFileName + ")";
  return label;
}
}  // namespace

void Sequence::validate() const {
  if (frames.empty()) throw Error("sequence '" + name + "': has no frames");
  const bool centers = hasCenters();
  const Eigen::Index k = centers ? frames.front().centers->rows() : 0;
  // The index range of every frame's triangles, in parallel (a long sequence holds hundreds
  // of millions of indices); errors are then reported for the first bad frame.
  std::vector<std::pair<int32_t, int32_t>> range(frames.size(), {0, -1});
  tbb::parallel_for(size_t{0}, frames.size(), [&](size_t f) {
    const Triangles& t = frames[f].triangles;
    if (t.size() > 0) range[f] = {t.minCoeff(), t.maxCoeff()};
  });
  for (size_t f = 0; f < frames.size(); ++f) {
    const Frame& frame = frames[f];
    if (frame.vertices.rows() == 0 || frame.triangles.rows() == 0)
      throw Error(frameLabel(frame, f) + ": empty mesh (expected at least one triangle)");
    if (frame.centers.has_value() != centers)
      throw Error(frameLabel(frame, f) + ": " + (centers ? "has no centers" : "has centers") +
                  " but frame 0 " + (centers ? "has" : "has none") +
                  " (either every frame has centers or none has)");
    if (centers && frame.centers->rows() != k)
      throw Error(frameLabel(frame, f) + ": " + std::to_string(frame.centers->rows()) +
                  " centers, expected " + std::to_string(k) + " as in frame 0");
    const auto [minIndex, maxIndex] = range[f];
    if (minIndex < 0 || maxIndex >= frame.vertices.rows())
      throw Error(frameLabel(frame, f) + ": triangle index out of range (expected 0.." +
                  std::to_string(frame.vertices.rows() - 1) + ")");
    if (frame.surface)
      frame.surface->check(frame.vertices.rows(), frame.triangles.rows(), frameLabel(frame, f));
  }
}

}  // namespace tvm
