#pragma once
// The paint tool's model side: a press or drag of the P tool on center c of the current
// frame writes the Paint dock's choice — a weight, a lock or an unlock — into every center
// within the dock's radius of c in that frame. Center i is the same body part in every
// frame, so the mask holds for all of them. The mask is part of the brush settings
// (Brush::paint, Brush::locked): the next commit uses it and the edit log records it; a
// paint stroke itself commits nothing, but it is an undo step among the edits
// (EditController::paintMask), as are Clear weights, Clear locks and Invert locks. It also
// chooses what the centers overlay shows.
#include <QObject>
#include <vector>

#include "pipeline/edit/brush.h"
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

  // Per center: the painted weight (1 where nothing is painted) and 1 for locked, else 0.
  static std::vector<float> paintedWeights(const Brush& brush, int centers);
  static std::vector<float> lockMask(const Brush& brush, int centers);
  // The ascending indices of the centers a lock mask marks.
  static std::vector<int32_t> lockedOf(const std::vector<float>& locks);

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
