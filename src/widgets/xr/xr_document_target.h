#pragma once
// A controller's edits straight on an EditDocument (no window, no worker): the grab commits
// with commitDrag on return, undo and redo are the document's, the frame and the brush are
// kept here. For tests and benches; the workstation uses app/gui/vr_edit_target.h.
#include "pipeline/edit/edit_document.h"
#include "widgets/xr/xr_edit_target.h"

namespace tvm {

class XrDocumentTarget : public XrEditTarget {
 public:
  explicit XrDocumentTarget(EditDocument& document) : document_(document) {}
  void setStroke(int frame, const Brush& brush, const CarrySettings& carry);
  int frame() const { return frame_; }
  const Brush& brush() const { return brush_; }
  int hovered() const { return hovered_; }

  Points centers() const override;
  bool canEdit() const override { return true; }
  bool beginGrab(int center) override;
  void updateGrab(const RigidEffector& motion) override;
  Commit endGrab() override;
  void cancelGrab() override;
  void hover(int center) override { hovered_ = center; }
  void undo() override;
  void redo() override;
  void stepFrames(int step) override;
  void scaleBrushRadius(double factor) override { brush_.falloff.radius *= factor; }

 private:
  EditDocument& document_;
  int frame_ = 0;
  Brush brush_;
  CarrySettings carry_;
  int hovered_ = -1;
};

}  // namespace tvm
