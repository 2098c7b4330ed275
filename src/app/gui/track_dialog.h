#pragma once
// Sequence > Track…: the tracker's parameters (as `tvm track` takes them), run on a worker
// thread with progress and Cancel, writing the tracked copy into a new folder beside the
// input (never into it) the way `tvm track` writes it (trackIntoNewFolder, tracking_run.h):
// frame by frame, so a cancelled run keeps its finished frames; with Refine at the end.
// tracked() follows with the written folder, for the window to open. When the output folder
// holds an interrupted run (cancelled here, Ctrl-C of `tvm track`, a crash), the dialog says
// so and offers to resume it with the run's own parameters.
#include <QDialog>
#include <QString>
#include <memory>

#include "pipeline/model/sequence.h"
#include "pipeline/track/tracking_settings.h"

class QCheckBox;
class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace tvm {

class BackgroundJob;

class TrackDialog : public QDialog {
  Q_OBJECT

 public:
  // `sequence` as loaded from `inputFolder` (the dialog tracks this copy, without reloading).
  TrackDialog(std::shared_ptr<const Sequence> sequence, const QString& inputFolder,
              QWidget* parent = nullptr);
  ~TrackDialog() override;

  void setSettings(const TrackingSettings& settings);
  TrackingSettings settings() const;
  CentersFormat centersFormat() const;
  QString outputFolder() const;
  void setOutputFolder(const QString& folder);

  // Starts tracking on the worker; false when it runs already or the fields are invalid.
  bool start();
  // Continues the interrupted run in the output folder on the worker; false when none is
  // there or a job runs already.
  bool resume();
  // True when the output folder holds an interrupted run (the Resume button shows).
  bool canResume() const { return interrupted_; }
  // Stops a running tracking (the frames finished so far stay, resumable, as `tvm track`
  // keeps them on Ctrl-C; a run stopped before its first frame, or a refined one, leaves
  // nothing); without one, closes the dialog.
  void cancel();
  bool isRunning() const;
  // Blocks until a running tracking is done and its outcome delivered (tests).
  void waitForJob();

 signals:
  void tracked(const QString& folder);
  void cancelled();
  void failed(const QString& message);

 private:
  QFormLayout* buildForm();
  void setRunning(bool running);
  void onFinished(bool cancelled, const QString& error);
  // Looks for an interrupted run in the output folder and shows Resume when there is one.
  void checkForInterruptedRun();

  std::shared_ptr<const Sequence> sequence_;
  QString input_;
  BackgroundJob* job_;
  std::shared_ptr<QString> written_;  // set by the worker
  QSpinBox *centers_, *grid_, *seed_, *lloyd_, *maxIterations_;
  QDoubleSpinBox *beta_, *restWeight_, *restTolerance_, *convergence_, *alpha_;
  QComboBox *inside_, *filter_, *format_;
  QCheckBox *perFrameVoxels_, *refine_;
  QLineEdit* output_;
  QLabel* status_;
  QProgressBar* progress_;
  QPushButton *track_, *resume_, *cancel_;
  bool interrupted_ = false, resuming_ = false;
};

}  // namespace tvm
