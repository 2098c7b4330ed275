#pragma once
// The Move / Rotate / Scale tool actions (W, E, R as in DCC tools) and Paint (P: the brush's
// weights and locks, mask_painter.h), one checked at a time,
// for a toolbar and a menu. They write the tool into the EditController and follow it.
#include <QObject>

class QAction;
class QActionGroup;
class QMenu;
class QToolBar;

namespace tvm {

class EditController;

class EditToolActions : public QObject {
  Q_OBJECT

 public:
  EditToolActions(EditController& edit, QObject* parent);

  void addTo(QToolBar* bar, QMenu* menu) const;
  QAction* move() const { return move_; }
  QAction* rotate() const { return rotate_; }
  QAction* scale() const { return scale_; }
  QAction* paint() const { return paint_; }

 private:
  QActionGroup* group_;
  QAction *move_, *rotate_, *scale_, *paint_;
};

}  // namespace tvm
