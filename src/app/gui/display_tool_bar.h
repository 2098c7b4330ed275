#pragma once
// The Display toolbar: the mesh opacity slider (lower it to see the centers inside the body),
// the centers on/off box and the view actions' display buttons (view_actions.h). It writes
// the user's choice into the ViewerModel and follows the model, blocking its own signals.
#include <QObject>

class QCheckBox;
class QMainWindow;
class QSlider;

namespace tvm {

class ViewActions;
class ViewerModel;

class DisplayToolBar : public QObject {
  Q_OBJECT

 public:
  DisplayToolBar(QMainWindow& window, ViewerModel& model, ViewActions& view);

 private:
  QSlider* opacity_;
  QCheckBox* centers_;
};

}  // namespace tvm
