#pragma once
// Undo history: each committed stroke is one step, stored as sparse deltas (only the centers
// it changed, before and after), bounded by a memory cap with the oldest steps dropped.
#include <Eigen/Geometry>
#include <cstddef>
#include <deque>
#include <string>
#include <vector>

#include "pipeline/model/geometry.h"

namespace tvm {

struct FrameDelta {
  int frame = 0;
  std::vector<int32_t> centers;        // ascending
  Points offsetsBefore, offsetsAfter;  // #changed × 3
  // Empty when the step changed no rotation in this frame.
  std::vector<Eigen::Quaternionf> rotationsBefore, rotationsAfter;

  size_t bytes() const {
    return sizeof(FrameDelta) + centers.size() * 4 + 2 * 12 * centers.size() +
           (rotationsBefore.size() + rotationsAfter.size()) * sizeof(Eigen::Quaternionf);
  }
};

struct EditStep {
  std::string description;
  std::vector<FrameDelta> frames;  // frames the step changed, ascending
  size_t bytes() const;
};

struct HistoryEntry {
  std::string description;
  size_t bytes = 0;
  bool undone = false;  // on the redo side
};

class EditHistory {
 public:
  explicit EditHistory(size_t capacityBytes) : capacity_(capacityBytes) {}

  // Adds a step, clears the redo side, drops the oldest steps beyond the cap (the newest
  // step is always kept). Returns how many old steps were dropped.
  int push(EditStep step);
  bool canUndo() const { return !done_.empty(); }
  bool canRedo() const { return !undone_.empty(); }
  // Moves the newest step to the redo side and returns it (canUndo() must hold).
  const EditStep& undo();
  // Moves the newest undone step back and returns it (canRedo() must hold).
  const EditStep& redo();
  // Oldest first: the undoable steps, then the redoable ones (next redo first).
  std::vector<HistoryEntry> entries() const;
  size_t bytes() const { return bytes_; }
  size_t capacity() const { return capacity_; }

 private:
  size_t capacity_;
  size_t bytes_ = 0;
  std::deque<EditStep> done_;
  std::vector<EditStep> undone_;  // next redo at the back
};

}  // namespace tvm
