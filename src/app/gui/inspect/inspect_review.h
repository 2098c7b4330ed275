#pragma once
// The Inspect workspace's review of the open folder: read when the folder opens
// (review_store.h), edited in the Review dock, saved with the folder's state after every
// change, shown as marks under the timeline (taller: more severe), and written into every
// copy File > Save makes.
#include <QObject>
#include <QString>

#include "pipeline/quality/review_file.h"

namespace tvm {

class EditController;
class FrameMarksBar;
class ReviewPanel;
class TimelineWidget;

class InspectReview : public QObject {
  Q_OBJECT

 public:
  InspectReview(ReviewPanel& panel, TimelineWidget& timeline, EditController& edit,
                QObject* parent);

  // A new folder (empty: an in-memory sequence, nothing saved).
  void open(const QString& folder, int frames, int centers);
  const Review& review() const { return review_; }

 signals:
  // Where the review came from, or what could not be read or written.
  void statusChanged(const QString& status);

 private:
  void onEdited();
  void showMarks();

  ReviewPanel& panel_;
  FrameMarksBar* marks_;
  QString folder_;
  int frames_ = 0;
  Review review_;
};

}  // namespace tvm
