#pragma once
// The Paint dock: what the paint tool (P) paints into the brush's per-center mask — a
// weight in [0, 1], or locks, or unlocks — within a radius (scene units) of the picked
// center; buttons to clear the weights, clear or invert the locks; the count of locked
// centers; and what the centers overlay is coloured by. It only shows and reports: the
// painting itself is the app's (mask_painter.h). The mode, value and colour-by choice are
// kept in QSettings for the next start.
#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QMenu;
class QPushButton;

namespace tvm {

enum class PaintMode { Weight, Lock, Unlock };
// What the centers overlay shows: the brush's falloff around the hovered center, the
// painted weights, or the lock mask.
enum class CenterColoring { Falloff, PaintedWeights, LockMask };

class MaskPanel : public QWidget {
  Q_OBJECT

 public:
  explicit MaskPanel(QWidget* parent = nullptr);

  PaintMode mode() const;
  void setMode(PaintMode mode);
  double value() const;
  void setValue(double value);
  double radius() const;
  void setRadius(double radius);  // from the model: no signal back
  CenterColoring coloring() const;
  void setColoring(CenterColoring coloring);
  void setLockedCount(int locked, int centers);
  // The colour-by choice as checkable actions in `menu` (View > Colour centers by), kept in
  // step with the dock's box.
  void addColoringActions(QMenu* menu);

 signals:
  void coloringChanged(tvm::CenterColoring coloring);
  void modeChanged(tvm::PaintMode mode);
  void radiusChanged(double radius);
  void clearWeightsRequested();
  void clearLocksRequested();
  void invertLocksRequested();

 private:
  QComboBox* mode_;
  QDoubleSpinBox* value_;
  QDoubleSpinBox* radius_;
  QComboBox* coloring_;
  QPushButton* clearWeights_;
  QPushButton* clearLocks_;
  QPushButton* invertLocks_;
  QLabel* locked_;
};

}  // namespace tvm
