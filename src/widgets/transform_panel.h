#pragma once
// The transform dock: the current stroke's values as numbers — the translation of a move,
// the angle (and axis) of a rotation, the factor of a scale — and fields to type them. It
// shows the model's values (setValues blocks its signals); Apply reports the typed values,
// which the editing model commits as one stroke (one undo step) on the selected center.
#include <QWidget>

#include "widgets/edit_tool.h"
#include "widgets/transform_values.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QStackedWidget;

namespace tvm {

class TransformPanel : public QWidget {
  Q_OBJECT

 public:
  explicit TransformPanel(QWidget* parent = nullptr);

  // From the model: no signal back.
  void setValues(const TransformValues& values);
  void setTool(EditTool tool);
  // What the values belong to ("center 12, frame 3", or why Apply is off).
  void setTarget(const QString& text, bool canApply);
  TransformValues values() const;

  QDoubleSpinBox* translationBox(int axis) const { return translation_[axis]; }
  QDoubleSpinBox* angleBox() const { return angle_; }
  QComboBox* axisBox() const { return axis_; }
  QDoubleSpinBox* factorBox() const { return factor_; }
  QPushButton* applyButton() const { return apply_; }

 signals:
  void applyRequested(const tvm::TransformValues& values);

 private:
  EditTool tool_ = EditTool::Move;
  QStackedWidget* pages_;
  QDoubleSpinBox* translation_[3];
  QDoubleSpinBox* angle_;
  QComboBox* axis_;
  QDoubleSpinBox* factor_;
  QLabel* target_;
  QPushButton* apply_;
};

}  // namespace tvm
