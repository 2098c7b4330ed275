#include "app/gui/inspect/inspect_review.h"

#include <algorithm>
#include <vector>

#include "app/gui/edit_controller.h"
#include "app/gui/inspect/review_store.h"
#include "pipeline/model/error.h"
#include "widgets/frame_marks_bar.h"
#include "widgets/review_panel.h"
#include "widgets/timeline_widget.h"

namespace tvm {

InspectReview::InspectReview(ReviewPanel& panel, TimelineWidget& timeline, EditController& edit,
                             QObject* parent)
    : QObject(parent), panel_(panel) {
  marks_ = new FrameMarksBar(timeline.slider(), &timeline);
  marks_->setObjectName(QStringLiteral("reviewMarks"));
  marks_->setToolTip(tr("Frames with review notes (taller: more severe)"));
  timeline.addTrackRow(marks_);
  connect(&panel_, &ReviewPanel::reviewEdited, this, &InspectReview::onEdited);
  // A copy without its review would lose the notes: an empty review is not written.
  connect(&edit, &EditController::saved, this, [this](const QString& target) {
    if (review_.notes.empty() && !review_.verdict) return;
    try {
      writeReviewIntoCopy(target, review_);
    } catch (const Error& e) {
      emit statusChanged(
          tr("The review was not written into the copy: %1").arg(QString::fromUtf8(e.what())));
    }
  });
}

void InspectReview::open(const QString& folder, int frames, int centers) {
  folder_ = folder;
  frames_ = frames;
  QString note;
  review_ = frames > 0 && !folder.isEmpty() ? loadReview(folder, &note) : Review{};
  panel_.setReview(review_);
  panel_.setFrameCount(frames);
  panel_.setCenterCount(centers);
  showMarks();
  emit statusChanged(note);
}

void InspectReview::onEdited() {
  review_ = panel_.review();
  showMarks();
  if (folder_.isEmpty()) return;
  try {
    saveReviewState(folder_, review_);
  } catch (const Error& e) {
    emit statusChanged(tr("The review was not saved: %1").arg(QString::fromUtf8(e.what())));
  }
}

// Each frame's most severe note: info a quarter of the bar's height … critical all of it.
void InspectReview::showMarks() {
  std::vector<float> marks(static_cast<size_t>(frames_), 0.0f);
  const int last = std::max(0, frames_ - 1);
  for (const ReviewNote& note : review_.notes) {
    const float height = (static_cast<float>(note.severity) + 1.0f) / 4.0f;
    const int from = std::clamp(note.firstFrame.value_or(0), 0, last);
    const int to = std::clamp(note.lastFrame.value_or(last), 0, last);
    for (int f = from; f <= to && f < frames_; ++f)
      marks[static_cast<size_t>(f)] = std::max(marks[static_cast<size_t>(f)], height);
  }
  marks_->setMarks(std::move(marks));
}

}  // namespace tvm
