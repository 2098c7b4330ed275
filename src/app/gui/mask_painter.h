#pragma once
// The paint tool's model side: a press or drag of the P tool on center c of the current
// frame writes the Paint dock's choice — a weight, a lock or an unlock — into every center
// within the dock's radius of c in that frame. Center i is the same body part in every
// frame, so the mask holds for all of them. The mask is the edit document's
// (pipeline/edit/paint_mask.h): every stroke made with the tools carries it and the edit
// log records it; a paint drag itself commits nothing, but it is an undo step among the
// edits, as are Clear weights, Clear locks and Invert locks. It also chooses what the
// centers overlay shows.
#include <QObject>
#include <vector>

#include "pipeline/edit/paint_mask.h"
#include "widgets/mask_panel.h"

namespace tvm {

class EditController;
class ViewerModel;

class MaskPainter : public QObject {
  Q_OBJECT

 public:
  MaskPainter(EditController& edit, ViewerModel& model, MaskPanel& panel, QObject* parent);

  // Paints around `center` of the current frame; false when there is nothing to paint.
  bool paintAt(int center);
  void clearWeights();
  void clearLocks();
  void invertLocks();

  // The overlay's quantity: the dock's choice, or with the paint tool what it paints.
  CenterColoring coloring() const;
  double radius() const;

 signals:
  // The overlay's quantity or radius may have changed.
  void viewChanged();

 private:
  void onSessionChanged();
  void updateCount();

  EditController& edit_;
  ViewerModel& model_;
  MaskPanel& panel_;
  double spacing_ = 0;  // of the session the radius default was taken from
};

}  // namespace tvm
