#pragma once
// The edit document's one undo history. A step is either an edit (a committed stroke and
// what it changed in every frame) or a mask change (a paint stroke, Clear weights, Clear
// locks, Invert locks: the mask before and after), in the order the user made them, each
// with the row text the history list shows. Bounded by a memory cap: beyond it the oldest
// steps are dropped (the newest is always kept); a dropped edit stays applied, it just can
// no longer be undone.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "pipeline/edit/edit_step.h"
#include "pipeline/edit/operation.h"
#include "pipeline/edit/paint_mask.h"

namespace tvm {

struct HistoryStep {
  enum class Kind { Edit, Mask };
  Kind kind = Kind::Edit;
  uint64_t id = 0;   // unique within a document, increasing
  std::string text;  // the history row

  // Kind::Edit
  Stroke stroke;
  EditStep changes;
  // Kind::Mask
  PaintMask before, after;

  bool isEdit() const { return kind == Kind::Edit; }
  size_t bytes() const;
};

class EditHistory {
 public:
  explicit EditHistory(size_t capacityBytes) : capacity_(capacityBytes) {}

  // Adds a step, clears the redo side and drops the oldest steps beyond the cap; returns
  // the dropped ones (oldest first) so their edits can stay in the log.
  std::vector<HistoryStep> push(HistoryStep step);
  bool canUndo() const { return !done_.empty(); }
  bool canRedo() const { return !undone_.empty(); }
  // Moves the newest step to the redo side and returns it (canUndo() must hold).
  const HistoryStep& undo();
  // Moves the newest undone step back and returns it (canRedo() must hold).
  const HistoryStep& redo();
  // The newest applied step, for a paint drag that merges into it (canUndo() must hold).
  HistoryStep& newest();
  // Drops the newest applied step without undoing it (a paint drag that changed nothing).
  void popNewest();

  // Oldest first; the next redo is undone().back().
  const std::deque<HistoryStep>& done() const { return done_; }
  const std::vector<HistoryStep>& undone() const { return undone_; }
  size_t bytes() const;
  size_t capacity() const { return capacity_; }

 private:
  size_t capacity_;
  std::deque<HistoryStep> done_;
  std::vector<HistoryStep> undone_;  // next redo at the back
};

}  // namespace tvm
