#include "app/gui/shown_frames.h"

#include <algorithm>
#include <cstring>

namespace tvm {

namespace {

bool sameState(const CenterState& a, const CenterState& b) {
  if (a.offsets.rows() != b.offsets.rows() || a.rotations.size() != b.rotations.size())
    return false;
  // memcmp of an empty container's null data() is undefined even for 0 bytes.
  return (a.offsets.size() == 0 ||
          std::memcmp(a.offsets.data(), b.offsets.data(), sizeof(float) * a.offsets.size()) == 0) &&
         (a.rotations.empty() || std::memcmp(a.rotations.data(), b.rotations.data(),
                                             sizeof(Eigen::Quaternionf) * a.rotations.size()) == 0);
}

}  // namespace

ShownFrames::ShownFrames(std::shared_ptr<Sequence> copy) : sequence_(std::move(copy)) {
  const int centers = sequence_->centersPerFrame();
  states_.assign(static_cast<size_t>(sequence_->frameCount()), CenterState::identity(centers));
  edited_.assign(static_cast<size_t>(sequence_->frameCount()), 0.0f);
}

int ShownFrames::update(const EditSession& session) {
  if (!sequence_) return 0;
  int updated = 0;
  for (int f = 0; f < session.frameCount(); ++f) {
    const CenterState& state = session.centerState(f);
    CenterState& shown = states_[static_cast<size_t>(f)];
    if (sameState(state, shown)) continue;
    Frame& frame = sequence_->frames[static_cast<size_t>(f)];
    frame.vertices = session.vertices(f);
    frame.centers = session.centers(f);
    shown = state;
    ++updated;
  }
  float largest = 0.0f;
  for (int f = 0; f < session.frameCount(); ++f) {
    const Points& offsets = session.centerState(f).offsets;
    const float moved = offsets.rows() ? offsets.rowwise().norm().maxCoeff() : 0.0f;
    edited_[static_cast<size_t>(f)] = moved;
    largest = std::max(largest, moved);
  }
  if (largest > 0.0f)
    for (float& value : edited_)
      value /= largest;
  lastUpdated_ = updated;
  return updated;
}

}  // namespace tvm
