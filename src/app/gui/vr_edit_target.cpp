#include "app/gui/vr_edit_target.h"

#include <QAction>

#include "app/gui/edit_controller.h"
#include "app/gui/edit_input.h"
#include "app/gui/main_window.h"

namespace tvm {

Points VrEditTarget::centers() const {
  const EditController& edit = window_.editController();
  if (edit.input().isDragging()) return edit.input().previewCenters();
  // The viewer's copy of the shown frame: readable while a commit holds the document.
  const Frame* frame = window_.model().frame();
  if (!edit.hasSession() || !frame || !frame->centers || !window_.model().centersVisible())
    return {};
  return *frame->centers;
}

bool VrEditTarget::canEdit() const {
  return window_.editController().canEdit();
}

bool VrEditTarget::beginGrab(int center) {
  return window_.editController().input().beginGrab(center);
}

void VrEditTarget::updateGrab(const RigidEffector& motion) {
  window_.editController().input().dragRigid(motion);
}

XrEditTarget::Commit VrEditTarget::endGrab() {
  EditController& edit = window_.editController();
  if (!edit.input().isDragging()) return Commit::None;
  edit.input().endDrag();  // a stroke that moves something starts the commit job on the worker
  return edit.jobs().running() == EditJobs::Job::Commit ? Commit::Running : Commit::None;
}

void VrEditTarget::cancelGrab() {
  window_.editController().input().cancelDrag();
}

void VrEditTarget::hover(int center) {
  window_.editController().input().setHoveredCenter(center);
}

void VrEditTarget::undo() {
  if (window_.undoAction()->isEnabled()) window_.undoAction()->trigger();
}

void VrEditTarget::redo() {
  if (window_.redoAction()->isEnabled()) window_.redoAction()->trigger();
}

void VrEditTarget::stepFrames(int step) {
  ViewerModel& model = window_.model();
  model.setCurrentFrame(model.currentFrame() + step);
}

void VrEditTarget::scaleBrushRadius(double factor) {
  EditController& edit = window_.editController();
  BrushSettings settings = edit.brushSettings();
  settings.brush.falloff.radius *= factor;
  edit.setBrushSettings(settings);
}

}  // namespace tvm
