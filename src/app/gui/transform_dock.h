#pragma once
// The transform dock: a TransformPanel kept in step with the EditController (the values of
// the stroke being dragged, else of the last one, and the selected center they apply to);
// Apply commits the typed values as one stroke. A View rotation turns about the camera's
// line of sight.
#include <QDockWidget>

namespace tvm {

class EditController;
class TransformPanel;
class ViewerModel;
class VtkViewport;

class TransformDock : public QDockWidget {
  Q_OBJECT

 public:
  TransformDock(EditController& edit, ViewerModel& model, VtkViewport& viewport, QWidget* parent);
  TransformPanel* panel() const { return panel_; }

 private:
  void refresh();

  EditController& edit_;
  ViewerModel& model_;
  VtkViewport& viewport_;
  TransformPanel* panel_;
};

}  // namespace tvm
