#pragma once
// The frames the viewer shows while a document is edited: a copy of the sequence made with
// the document (on the worker), updated in place on the GUI thread — the only one that
// reads it — for just the frames whose center state changed, so an edit or an undo does not
// copy every frame. Also how much each frame is edited, for the timeline's marks.
#include <memory>
#include <vector>

#include "pipeline/edit/edit_session.h"

namespace tvm {

class ShownFrames {
 public:
  ShownFrames() = default;
  // `copy` shows the original frames (every center state the identity).
  explicit ShownFrames(std::shared_ptr<Sequence> copy);

  bool empty() const { return !sequence_; }
  const std::shared_ptr<Sequence>& sequence() const { return sequence_; }
  // Brings the copy to the session's current state; returns how many frames it copied.
  int update(const EditSession& session);
  // How many frames the last update copied, and how long showing them took (the update and
  // the viewer's redraw, timed by whoever shows them): the status bar's commit report.
  int lastFramesUpdated() const { return lastUpdated_; }
  double lastShowSeconds() const { return lastShowSeconds_; }
  void setLastShowSeconds(double seconds) { lastShowSeconds_ = seconds; }
  // Per frame, its largest center offset relative to the most edited frame's: 0 … 1.
  const std::vector<float>& editedFrames() const { return edited_; }

 private:
  std::shared_ptr<Sequence> sequence_;
  std::vector<CenterState> states_;  // what sequence_ shows, per frame
  std::vector<float> edited_;
  int lastUpdated_ = 0;
  double lastShowSeconds_ = 0;
};

}  // namespace tvm
