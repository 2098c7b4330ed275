#pragma once
// The workstation's side of a VR controller's edits (xr_edit_target.h): the same calls the
// mouse makes, through the main window's EditController — the grab previews in the current
// frame (the desktop viewport shows it too), the release commits on the controller's worker,
// undo and redo are the window's Edit menu actions (Ctrl+Z's history), a frame step moves
// the viewer's frame (the timeline follows) and the radius goes through the brush settings
// (the brush dock follows).
#include "widgets/xr/xr_edit_target.h"

namespace tvm {

class MainWindow;

class VrEditTarget : public XrEditTarget {
 public:
  explicit VrEditTarget(MainWindow& window) : window_(window) {}

  Points centers() const override;
  bool canEdit() const override;
  bool beginGrab(int center) override;
  void updateGrab(const RigidEffector& motion) override;
  Commit endGrab() override;
  void cancelGrab() override;
  void hover(int center) override;
  void undo() override;
  void redo() override;
  void stepFrames(int step) override;
  void scaleBrushRadius(double factor) override;

 private:
  MainWindow& window_;
};

}  // namespace tvm
