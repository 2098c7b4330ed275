#include "pipeline/edit/edited_vertices.h"

#include <algorithm>
#include <cstring>

namespace tvm {

std::unique_ptr<float[]> EditedVertices::copyChunk(const Points& original, int32_t chunk) const {
  auto positions = std::make_unique_for_overwrite<float[]>(3 * kChunk);
  const int32_t first = chunk * kChunk;
  const int32_t n = std::min<int32_t>(kChunk, static_cast<int32_t>(original.rows()) - first);
  if (const float* current = chunks_.empty() ? nullptr : chunks_[chunk].get())
    std::memcpy(positions.get(), current, sizeof(float) * 3 * n);
  else
    for (int32_t j = 0; j < n; ++j)
      for (int a = 0; a < 3; ++a)
        positions[3 * j + a] = original(first + j, a);
  return positions;
}

float* EditedVertices::at(const Points& original, int32_t v) {
  if (chunks_.empty()) chunks_.resize((original.rows() + kChunk - 1) / kChunk);
  const int32_t chunk = v / kChunk;
  if (!chunks_[chunk]) {
    chunks_[chunk] = copyChunk(original, chunk);
    bytes_ += 12 * kChunk;
  }
  return chunks_[chunk].get() + 3 * (v % kChunk);
}

float* EditedVertices::stage(Staged& staged, const Points& original, int32_t v) {
  const size_t chunkCount = (original.rows() + kChunk - 1) / kChunk;
  // Reserved here, so installing never allocates; an empty table means the same as none.
  if (chunks_.empty()) chunks_.resize(chunkCount);
  if (staged.slotOf_.empty()) staged.slotOf_.assign(chunkCount, -1);
  const int32_t chunk = v / kChunk;
  int32_t& slot = staged.slotOf_[chunk];
  if (slot < 0) {
    slot = static_cast<int32_t>(staged.chunks_.size());
    staged.chunks_.emplace_back(chunk, copyChunk(original, chunk));
  }
  return staged.chunks_[slot].second.get() + 3 * (v % kChunk);
}

void EditedVertices::install(Staged& staged) noexcept {
  for (auto& [chunk, positions] : staged.chunks_) {
    if (!chunks_[chunk]) bytes_ += 12 * kChunk;
    chunks_[chunk] = std::move(positions);
  }
  staged.chunks_.clear();
  staged.slotOf_.clear();
}

Points EditedVertices::current(const Points& original) const {
  Points out = original;
  const int32_t nv = static_cast<int32_t>(original.rows());
  for (size_t c = 0; c < chunks_.size(); ++c) {
    if (!chunks_[c]) continue;
    const int32_t first = static_cast<int32_t>(c) * kChunk;
    const int32_t n = std::min<int32_t>(kChunk, nv - first);
    std::memcpy(out.row(first).data(), chunks_[c].get(), sizeof(float) * 3 * n);
  }
  return out;
}

}  // namespace tvm
