#pragma once
// What the viewport shows of the brush: the centers coloured by the brush's weights around
// the focus center (the hovered or dragged one), or by the painted weights or the lock mask
// when those are chosen or painted (mask_painter.h); the brush radius around the focus; and
// the hover and selection highlights.
#include <Eigen/Core>
#include <optional>

namespace tvm {

class BrushPresenter;
class CentersPresenter;
class EditController;
class MaskPainter;
class ViewerModel;

class BrushOverlay {
 public:
  BrushOverlay(const EditController& edit, const ViewerModel& model, CentersPresenter& centers,
               BrushPresenter& brush, const MaskPainter& painter);

  // Brings the overlay to the current state (the caller renders).
  void update();

 private:
  // The centers' position in the current frame as shown (the preview while dragging).
  std::optional<Eigen::Vector3d> positionOf(int center) const;
  void showMask(const std::optional<Eigen::Vector3d>& focusAt, double glyph);
  void showFalloff(int focus, const Eigen::Vector3d& focusAt, double glyph);

  const EditController& edit_;
  const ViewerModel& model_;
  CentersPresenter& centers_;
  BrushPresenter& brush_;
  const MaskPainter& painter_;
};

}  // namespace tvm
