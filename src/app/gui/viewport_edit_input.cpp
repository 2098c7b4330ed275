#include "app/gui/viewport_edit_input.h"

#include <Eigen/Core>
#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

#include "app/gui/edit_controller.h"
#include "app/gui/edit_input.h"
#include "app/gui/viewer_model.h"
#include "widgets/center_picking_style.h"
#include "widgets/centers_presenter.h"
#include "widgets/pivot_drag.h"
#include "widgets/pivot_handle.h"
#include "widgets/view_plane_drag.h"
#include "widgets/vtk_viewport.h"

namespace tvm {

ViewportEditInput::ViewportEditInput(VtkViewport& viewport, CentersPresenter& centers,
                                     EditController& edit, ViewerModel& model, QObject* parent)
    : QObject(parent),
      viewport_(viewport),
      centers_(centers),
      edit_(edit),
      model_(model),
      handle_(std::make_unique<PivotHandle>(viewport.renderer())) {
  CenterPickingStyle* style = viewport_.pickingStyle();
  style->press = [this](int x, int y) { return press(x, y); };
  style->drag = [this](int x, int y) { drag(x, y); };
  style->release = [this](int x, int y) { release(x, y); };
  style->hover = [this](int x, int y) { hover(x, y); };
  connect(&edit_, &EditController::selectionChanged, this, &ViewportEditInput::updateHandle);
  connect(&edit_.input(), &EditInput::toolChanged, this, &ViewportEditInput::updateHandle);
  connect(&edit_, &EditController::editingEnabledChanged, this, &ViewportEditInput::updateHandle);
  connect(&model_, &ViewerModel::currentFrameChanged, this, &ViewportEditInput::updateHandle);
  connect(&model_, &ViewerModel::framesReplaced, this, &ViewportEditInput::updateHandle);
  connect(&model_, &ViewerModel::centersVisibleChanged, this, &ViewportEditInput::updateHandle);
}

ViewportEditInput::~ViewportEditInput() {
  // The callbacks point here.
  CenterPickingStyle* style = viewport_.pickingStyle();
  style->press = nullptr;
  style->drag = style->release = style->hover = nullptr;
}

bool ViewportEditInput::press(int x, int y) {
  if (!edit_.canEdit() || !model_.centersVisible()) return false;
  if (edit_.input().tool() == EditTool::Paint) {
    const int center = paintTarget(x, y);
    if (center < 0 || !paintAt_ || !paintAt_(center)) return false;
    painting_ = true;
    return true;
  }
  if (edit_.input().tool() == EditTool::Move) {
    const int center = centers_.pick(x, y);
    if (center < 0 || !edit_.input().beginDrag(center)) return false;
    const Eigen::Vector3f anchor = edit_.input().previewCenters().row(center).transpose();
    move_ = std::make_unique<ViewPlaneDrag>(viewport_.renderer(), anchor.cast<double>(), x, y);
    viewport_.render();
    return true;
  }
  const int pivot = edit_.selectedCenter();
  if (pivot >= 0 && handle_->isVisible()) {
    const Eigen::Vector3d at = handle_->pivot();
    const Eigen::Vector2d onScreen = worldToDisplay(viewport_.renderer(), at).head<2>();
    const double distance = (Eigen::Vector2d(x, y) - onScreen).norm();
    if (distance >= PivotDrag::minimumPixels && distance <= PivotHandle::grabPixels &&
        edit_.input().beginDrag(pivot)) {
      turn_ = std::make_unique<PivotDrag>(viewport_.renderer(), at, x, y);
      return true;
    }
  }
  // Outside the handle: a click on a center makes it the pivot.
  const int center = centers_.pick(x, y);
  if (center < 0) return false;
  edit_.setSelectedCenter(center);
  return true;
}

void ViewportEditInput::drag(int x, int y) {
  if (painting_) {
    const int center = paintTarget(x, y);
    edit_.input().setHoveredCenter(center);
    if (center >= 0 && paintAt_) paintAt_(center);
  } else if (move_) {
    edit_.input().dragTo(move_->translation(x, y, viewport_.heldAxis()).cast<float>());
  } else if (turn_) {
    if (edit_.input().tool() == EditTool::Rotate) {
      const float angle = static_cast<float>(turn_->angle(x, y));
      edit_.input().dragRotate(turn_->axis().cast<float>(), angle);
    } else {
      edit_.input().dragScale(static_cast<float>(turn_->factor(x, y)));
    }
  }
}

void ViewportEditInput::release(int x, int y) {
  drag(x, y);
  painting_ = false;
  move_.reset();
  turn_.reset();
  edit_.input().endDrag();
}

void ViewportEditInput::hover(int x, int y) {
  int center = model_.centersVisible() && edit_.hasSession() ? centers_.pick(x, y) : -1;
  // The paint tool shows its radius only around a center a click there would paint.
  if (center >= 0 && edit_.input().tool() == EditTool::Paint && paintable_ && !paintable_(center))
    center = -1;
  edit_.input().setHoveredCenter(center);
}

namespace {

// How far on screen a paint stroke reaches for a center when none is under the mouse.
constexpr double kPaintReachPixels = 24.0;

}  // namespace

int ViewportEditInput::paintTarget(int x, int y) const {
  auto paintable = [this](int center) { return !paintable_ || paintable_(center); };
  const int picked = centers_.pick(x, y);
  if (picked >= 0 && paintable(picked)) return picked;
  const Frame* frame = model_.frame();
  if (!frame || !frame->centers) return -1;
  // The centers within reach on screen, nearest first; the first one drawn. Projecting a
  // thousand centers costs well under a millisecond, and only the few within reach get the
  // (costlier) visibility test.
  std::vector<std::pair<double, int>> reached;
  const Points& centers = *frame->centers;
  for (int i = 0; i < centers.rows(); ++i) {
    const Eigen::Vector3d at =
        worldToDisplay(viewport_.renderer(), centers.row(i).transpose().cast<double>());
    const double distance = (at.head<2>() - Eigen::Vector2d(x, y)).norm();
    if (distance < kPaintReachPixels) reached.emplace_back(distance, i);
  }
  std::sort(reached.begin(), reached.end());
  for (const auto& [distance, center] : reached)
    if (center != picked && paintable(center)) return center;
  return -1;
}

// The handle sits on the selected center of the shown frame, for the rotate and scale tools.
void ViewportEditInput::updateHandle() {
  const int pivot = edit_.selectedCenter();
  const Frame* frame = model_.frame();
  const bool show = edit_.input().tool() != EditTool::Move && edit_.hasSession() && pivot >= 0 &&
                    model_.centersVisible() && frame && frame->centers &&
                    pivot < frame->centers->rows();
  const bool wasVisible = handle_->isVisible();
  if (show) {
    // While dragging, the pivot is where it was at the press (it does not move).
    if (!edit_.input().isDragging()) {
      handle_->show(frame->centers->row(pivot).transpose().cast<double>(),
                    edit_.input().tool() == EditTool::Rotate ? PivotHandle::Shape::Ring
                                                             : PivotHandle::Shape::Square);
    }
  } else {
    handle_->hide();
  }
  if (show || wasVisible) viewport_.render();
}

}  // namespace tvm
