#include "pipeline/edit/edited_vertices.h"

namespace tvm {

float* EditedVertices::at(const FrameBinding& binding, const Points& original, int block, int i) {
  if (blocks_.empty()) blocks_.resize(binding.blockCount());
  std::unique_ptr<float[]>& positions = blocks_[block];
  if (!positions) {
    const auto vertices = binding.blockVertices(block);
    positions = std::make_unique_for_overwrite<float[]>(3 * vertices.size());
    for (size_t j = 0; j < vertices.size(); ++j)
      for (int a = 0; a < 3; ++a)
        positions[3 * j + a] = original(vertices[j], a);
    bytes_ += 12 * vertices.size();
  }
  return positions.get() + 3 * static_cast<size_t>(i);
}

Points EditedVertices::current(const FrameBinding& binding, const Points& original) const {
  Points out = original;
  for (size_t b = 0; b < blocks_.size(); ++b) {
    if (!blocks_[b]) continue;
    const auto vertices = binding.blockVertices(static_cast<int>(b));
    const float* p = blocks_[b].get();
    for (size_t j = 0; j < vertices.size(); ++j)
      for (int a = 0; a < 3; ++a)
        out(vertices[j], a) = p[3 * j + a];
  }
  return out;
}

}  // namespace tvm
