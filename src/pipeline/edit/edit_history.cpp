#include "pipeline/edit/edit_history.h"

#include <cassert>

namespace tvm {

size_t EditStep::bytes() const {
  size_t b = sizeof(EditStep) + description.size();
  for (const FrameDelta& f : frames)
    b += f.bytes();
  return b;
}

int EditHistory::push(EditStep step) {
  for (const EditStep& s : undone_)
    bytes_ -= s.bytes();
  undone_.clear();
  bytes_ += step.bytes();
  done_.push_back(std::move(step));
  int dropped = 0;
  while (bytes_ > capacity_ && done_.size() > 1) {
    bytes_ -= done_.front().bytes();
    done_.pop_front();
    ++dropped;
  }
  return dropped;
}

const EditStep& EditHistory::undo() {
  assert(canUndo());
  undone_.push_back(std::move(done_.back()));
  done_.pop_back();
  return undone_.back();
}

const EditStep& EditHistory::redo() {
  assert(canRedo());
  done_.push_back(std::move(undone_.back()));
  undone_.pop_back();
  return done_.back();
}

std::vector<HistoryEntry> EditHistory::entries() const {
  std::vector<HistoryEntry> e;
  for (const EditStep& s : done_)
    e.push_back({s.description, s.bytes(), false});
  for (auto it = undone_.rbegin(); it != undone_.rend(); ++it)
    e.push_back({it->description, it->bytes(), true});
  return e;
}

}  // namespace tvm
