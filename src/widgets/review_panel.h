#pragma once
// The reviewer's notes and verdict on a sequence (pipeline/quality/review_file.h): the list of
// notes, a form to flag a frame range and/or centers with a comment and a severity, and the
// verdict (approved / needs retracking / rejected) with who gave it and when. It edits a copy
// of the review and says so (reviewEdited); whoever owns the review saves it.
#include <QWidget>

#include "pipeline/quality/review_file.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSpinBox;

namespace tvm {

// "frames 12–30 · centers 17, 204 · major: left hand slides off the ball".
QString noteText(const ReviewNote& note);
// "17, 204" → {17, 204}; anything that is not a number in [0, centers) is left out.
std::vector<int> parseCenters(const QString& text, int centers);

class ReviewPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ReviewPanel(QWidget* parent = nullptr);

  void setReview(const Review& review);  // no reviewEdited() back
  const Review& review() const { return review_; }
  void setFrameCount(int frames);
  void setCenterCount(int centers) { centers_ = centers; }
  // The form's frame range starts at the frame shown; its centers at the selected one.
  void setCurrentFrame(int frame);
  void setSelectedCenter(int center);
  // The reviewer's name for new notes and the verdict (the login name by default).
  void setAuthor(const QString& author);

  // Adds the form's note (the Add button).
  void addNote();

 signals:
  void reviewEdited();
  // A note was double-clicked: show its first frame and first center.
  void noteActivated(int note);

 private:
  void showReview();
  void removeSelectedNote();
  void setVerdictFromForm();

  Review review_;
  int centers_ = 0;
  QString author_;
  QListWidget* list_;
  QSpinBox* first_;
  QSpinBox* last_;
  QCheckBox* allFrames_;
  QLineEdit* centersEdit_;
  QComboBox* severity_;
  QLineEdit* comment_;
  QPushButton* add_;
  QPushButton* remove_;
  QComboBox* verdict_;
  QLineEdit* verdictBy_;
  QLabel* verdictAt_;
};

}  // namespace tvm
