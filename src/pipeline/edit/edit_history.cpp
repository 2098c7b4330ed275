#include "pipeline/edit/edit_history.h"

#include <cassert>

namespace tvm {

size_t HistoryStep::bytes() const {
  const auto maskBytes = [](const PaintMask& m) {
    return m.weights.size() * sizeof(float) + m.locked.size() * sizeof(int32_t);
  };
  return sizeof(HistoryStep) + text.size() + changes.bytes() + maskBytes(before) +
         maskBytes(after) + maskBytes(maskOf(stroke.brush));
}

std::vector<HistoryStep> EditHistory::push(HistoryStep step) {
  undone_.clear();
  done_.push_back(std::move(step));
  std::vector<HistoryStep> dropped;
  size_t total = bytes();
  while (total > capacity_ && done_.size() > 1) {
    total -= done_.front().bytes();
    dropped.push_back(std::move(done_.front()));
    done_.pop_front();
  }
  return dropped;
}

const HistoryStep& EditHistory::undo() {
  assert(canUndo());
  undone_.push_back(std::move(done_.back()));
  done_.pop_back();
  return undone_.back();
}

const HistoryStep& EditHistory::redo() {
  assert(canRedo());
  done_.push_back(std::move(undone_.back()));
  undone_.pop_back();
  return done_.back();
}

HistoryStep& EditHistory::newest() {
  assert(canUndo());
  return done_.back();
}

void EditHistory::popNewest() {
  assert(canUndo());
  done_.pop_back();
}

size_t EditHistory::bytes() const {
  size_t b = 0;
  for (const HistoryStep& s : done_)
    b += s.bytes();
  for (const HistoryStep& s : undone_)
    b += s.bytes();
  return b;
}

}  // namespace tvm
