#pragma once
// A tablet pen's pressure on the brush: while the pen's tip is down in the viewport, the
// controller's brush is the user's with its strength or radius scaled by the pressure (the
// brush dock's "Pen pressure" choice), so the preview and the committed stroke follow the
// pen; when the pen goes up the user's own settings come back. A mouse never changes them.
#include <QObject>
#include <optional>

#include "widgets/brush_panel.h"

namespace tvm {

class EditController;
class VtkViewport;

class PenPressureBrush : public QObject {
  Q_OBJECT

 public:
  PenPressureBrush(VtkViewport& viewport, EditController& edit, const BrushPanel& panel,
                   QObject* parent = nullptr);

  // True while a pen stroke holds a scaled brush: the brush dock should keep showing the
  // user's settings, not the scaled ones.
  bool isScaling() const { return base_.has_value(); }

 private:
  void scale(double pressure);
  void restore();
  BrushSettings withCurrentMask(BrushSettings settings) const;

  EditController& edit_;
  const BrushPanel& panel_;
  std::optional<BrushSettings> base_;
};

}  // namespace tvm
