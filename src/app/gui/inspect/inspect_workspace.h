#pragma once
// The Inspect mode (issue 15): a workspace of docks the toolbar's Inspect button switches to
// (the editing docks are hidden meanwhile and come back after), for a QA reviewer to see how
// well a sequence is tracked. It measures the per-center metrics on a worker (progress and
// Cancel in its dock; cached per folder so a reopen is instant; measured again when an edit
// moves the centers, whose new key misses the cache), colours the centers by the chosen
// metric with a colour bar, plots the per-frame figures and the per-center histogram, lists
// the worst centers (a row shows its center at its worst frame with its trail and voxel
// cell), and keeps the reviewer's notes and verdict (inspect_review.h), which show as marks
// under the timeline and go into every saved copy and the exported report.
#include <QObject>
#include <QString>
#include <filesystem>
#include <memory>
#include <vector>

#include "app/gui/inspect/inspect_docks.h"
#include "app/gui/inspect/inspect_measurement.h"
#include "pipeline/quality/review_file.h"
#include "widgets/metric_centers_presenter.h"

class QAction;
class QMainWindow;

namespace tvm {

class BackgroundJob;
class CentersPresenter;
class EditController;
class InspectReview;
class InspectScene;
class MeshPresenter;
class TimelineWidget;
class ViewerModel;
class VtkViewport;

struct InspectWorkspaceParts {
  QMainWindow& window;
  ViewerModel& model;
  VtkViewport& viewport;
  CentersPresenter& centers;
  MeshPresenter& mesh;
  EditController& edit;
  TimelineWidget& timeline;
};

class InspectWorkspace : public QObject {
  Q_OBJECT

 public:
  explicit InspectWorkspace(const InspectWorkspaceParts& parts);
  ~InspectWorkspace() override;

  // The toolbar's checkable Inspect button and File > Export QA report….
  QAction* modeAction() const { return mode_; }
  QAction* exportAction() const { return export_; }
  void setActive(bool active);
  bool isActive() const { return active_; }

  // The metrics of the shown frames (null until measured, and while measuring again).
  const InspectMeasurement* measurement() const { return measured_.get(); }
  bool isMeasuring() const;
  // Blocks until a running measurement is done and delivered (for tests and closing).
  void waitForMeasurement();
  CenterMetric metric() const { return metric_; }
  void setMetric(CenterMetric metric);
  const MetricColoring& coloring() const { return coloring_; }
  void setColoring(const MetricColoring& coloring);
  // Shows center `center` at `frame`: selected, the camera on it, its trail and cell.
  void showCenter(int center, int frame);
  int selectedCenter() const { return selected_; }
  const Review& review() const;
  // File > Export QA report… without the dialog. Throws Error naming the file.
  void exportReport(const std::filesystem::path& out) const;

  InspectScene& scene() { return *scene_; }
  const InspectDocks& docks() const { return docks_; }

 signals:
  void measured();
  void measureFailed(const QString& message);

 protected:
  // Leaves Inspect mode when the window closes, so the layout it saves is the editing one.
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void connectModel();
  void connectDocks();
  void startMeasuring();
  void onMeasured(bool cancelled, const QString& error);
  void onSequenceChanged();
  void onFrameChanged();
  void showMetric();
  void recolor();
  void showOutliers();
  void showSelection();
  void showMeshDistances();
  void chooseReportFile();
  MetricColoring defaultColoring(CenterMetric metric) const;
  std::string colorBarTitle() const;

  InspectWorkspaceParts parts_;
  InspectDocks docks_;
  std::unique_ptr<InspectScene> scene_;
  BackgroundJob* job_;
  QAction* mode_;
  QAction* export_;
  InspectReview* review_;
  std::shared_ptr<InspectMeasurement> measured_;
  std::shared_ptr<InspectMeasurement> measuring_;  // filled on the worker
  bool stale_ = true;                              // the shown frames are not the measured ones
  bool active_ = false;
  QList<QDockWidget*> hiddenDocks_;  // the editing docks hidden while inspecting
  CenterMetric metric_ = CenterMetric::KabschRmsd;
  MetricColoring coloring_;
  int selected_ = -1;
  double radius_ = 1.0;
};

}  // namespace tvm
