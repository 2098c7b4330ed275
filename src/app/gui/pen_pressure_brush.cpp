#include "app/gui/pen_pressure_brush.h"

#include "app/gui/edit_controller.h"
#include "widgets/vtk_viewport.h"

namespace tvm {

PenPressureBrush::PenPressureBrush(VtkViewport& viewport, EditController& edit,
                                   const BrushPanel& panel, QObject* parent)
    : QObject(parent), edit_(edit), panel_(panel) {
  connect(&viewport, &VtkViewport::penPressed, this, &PenPressureBrush::scale);
  connect(&viewport, &VtkViewport::penMoved, this, &PenPressureBrush::scale);
  connect(&viewport, &VtkViewport::penReleased, this, &PenPressureBrush::restore);
}

void PenPressureBrush::scale(double pressure) {
  if (panel_.pressureTarget() == PressureTarget::None && !base_) return;
  if (!base_) base_ = edit_.brushSettings();
  edit_.setBrushSettings(withCurrentMask(withPressure(*base_, panel_.pressureTarget(), pressure)));
}

void PenPressureBrush::restore() {
  if (!base_) return;
  const BrushSettings base = *base_;
  base_.reset();
  edit_.setBrushSettings(withCurrentMask(base));
}

// A pen stroke of the paint tool paints the mask meanwhile: it is kept, not the press's.
BrushSettings PenPressureBrush::withCurrentMask(BrushSettings settings) const {
  settings.brush.paint = edit_.brushSettings().brush.paint;
  settings.brush.locked = edit_.brushSettings().brush.locked;
  return settings;
}

}  // namespace tvm
