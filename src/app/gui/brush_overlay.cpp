#include "app/gui/brush_overlay.h"

#include "app/gui/edit_controller.h"
#include "app/gui/edit_input.h"
#include "app/gui/mask_painter.h"
#include "app/gui/viewer_model.h"
#include "widgets/brush_presenter.h"
#include "widgets/centers_presenter.h"

namespace tvm {

BrushOverlay::BrushOverlay(const EditController& edit, const ViewerModel& model,
                           CentersPresenter& centers, BrushPresenter& brush,
                           const MaskPainter& painter)
    : edit_(edit), model_(model), centers_(centers), brush_(brush), painter_(painter) {}

std::optional<Eigen::Vector3d> BrushOverlay::positionOf(int center) const {
  if (center < 0) return std::nullopt;
  if (edit_.input().isDragging())
    return edit_.input().previewCenters().row(center).transpose().cast<double>();
  const Frame* frame = model_.frame();
  if (!frame || !frame->centers || center >= frame->centers->rows()) return std::nullopt;
  return frame->centers->row(center).transpose().cast<double>();
}

void BrushOverlay::update() {
  const double glyph = centers_.radius();
  const int focus = edit_.input().focusCenter();
  const std::optional<Eigen::Vector3d> focusAt = positionOf(focus);
  // The painted weights or the lock mask, when chosen or while painting (mask_painter.h).
  if (painter_.coloring() != CenterColoring::Falloff && edit_.hasSession() &&
      model_.centersVisible()) {
    showMask(focusAt, glyph);
  } else if (focusAt && model_.centersVisible()) {
    showFalloff(focus, *focusAt, glyph);
  } else {
    centers_.setActiveQuantity({});
    brush_.hideRadius();
    brush_.hideHover();
  }
  if (const auto selectedAt = positionOf(edit_.selectedCenter());
      selectedAt && model_.centersVisible()) {
    brush_.showSelected(*selectedAt, glyph);
  } else {
    brush_.hideSelected();
  }
}

void BrushOverlay::showMask(const std::optional<Eigen::Vector3d>& focusAt, double glyph) {
  const PaintMask painted = maskOf(edit_.brushSettings().brush);
  const int count = centers_.centerCount();
  ScalarQuantity mask;
  const bool weights = painter_.coloring() == CenterColoring::PaintedWeights;
  mask.values = weights ? paintedWeights(painted, count) : lockFlags(painted, count);
  mask.colorMap = weights ? ColorMap::Viridis : ColorMap::Mask;
  const std::string name = weights ? "paint" : "locks";
  centers_.setQuantity(name, std::move(mask));
  centers_.setActiveQuantity(name);
  brush_.hideRadius();
  if (focusAt) {
    if (edit_.input().tool() == EditTool::Paint) brush_.showRadius(*focusAt, painter_.radius());
    brush_.showHover(*focusAt, glyph);
  } else {
    brush_.hideHover();
  }
}

void BrushOverlay::showFalloff(int focus, const Eigen::Vector3d& focusAt, double glyph) {
  ScalarQuantity weights;
  weights.values = edit_.falloffWeights(model_.currentFrame(), focus);
  weights.colorMap = ColorMap::Viridis;
  if (static_cast<int>(weights.values.size()) == centers_.centerCount()) {
    centers_.setQuantity("falloff", std::move(weights));
    centers_.setActiveQuantity("falloff");
  }
  const Falloff& falloff = edit_.brushSettings().brush.falloff;
  if (falloff.shape == FalloffShape::Constant) {
    brush_.hideRadius();
  } else {
    brush_.showRadius(focusAt, falloff.radius);
  }
  brush_.showHover(focusAt, glyph);
}

}  // namespace tvm
