#pragma once
// The main window's status bar: the sequence's name, the frame ("Frame 3 of 0–99", from 0 as
// the CLI counts) and its vertex and center counts, following playback at ~10 Hz
// (rate_limited_call.h says why); the progress bar and Cancel of a load or an edit job; the
// last commit's time per stage, kept in view (a temporary message went away and was cut off
// on narrow windows; the tooltip holds it whole when it is elided); and the messages of a
// finished save, a cancelled edit or an undo.
#include <QObject>
#include <QString>
#include <QStringList>

class QProgressBar;
class QStatusBar;
class QToolButton;

namespace tvm {

class EditController;
class ElidedLabel;
class MeshPresenter;
class RateLimitedCall;
class ViewerModel;

// "Edit applied in 0.03 s: carry 2 ms, spread 5 ms, …": the last commit's report.
QString commitReport(const EditController& edit);

class WindowStatusBar : public QObject {
  Q_OBJECT

 public:
  WindowStatusBar(QStatusBar& bar, const ViewerModel& model, const MeshPresenter& mesh,
                  EditController& edit);

  // A load's progress: shown from 0 with `format` ("Loading %p%"), moved, hidden.
  void showProgress(const QString& format);
  void setProgress(double fraction, const QString& stage);
  void hideProgress();
  // What a finished load says: the frames (or that the sequence needs tracking), the
  // loader's warnings, then `notice` (a tracking run's, tracking_notice.h) if any.
  void showLoaded(const QStringList& warnings, const QString& notice);
  // The name, frame and counts now; requestUpdate() within ~100 ms.
  void update();
  void requestUpdate();
  // The commit report was of the previous sequence's edits.
  void clearCommitReport();

 private:
  void connectEditing();
  void showSaved(const QString& folder);

  QStatusBar& bar_;
  const ViewerModel& model_;
  const MeshPresenter& mesh_;
  EditController& edit_;
  ElidedLabel* name_;
  ElidedLabel* frame_;
  ElidedLabel* counts_;
  ElidedLabel* commit_;
  QProgressBar* progress_;
  QToolButton* cancel_;
  RateLimitedCall* redraw_;
};

}  // namespace tvm
