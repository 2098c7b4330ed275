#pragma once
// Mouse editing in the viewport with the current tool: the picking style's press, drag,
// release and hover go to the EditController.
//   Move: a press on a center drags it in the view plane (X, Y, Z held: along that axis).
//   Rotate / Scale: the selected center is the pivot, shown by a handle (pivot_handle.h); a
//   press inside the handle turns about the view axis through the pivot (or scales about it)
//   as the mouse goes around (or away from) it; a press on another center outside the
//   handle makes that center the pivot.
//   Paint: a press or drag paints around each center reached (`paintAt`): the one under the
//   mouse, else the one nearest on screen within a few pixels (over the mesh, say) — of the
//   centers that are drawn (`paintable`), so a hidden one is never hit.
// Anywhere else a press orbits the camera as before.
#include <QObject>
#include <functional>
#include <memory>

namespace tvm {

class CentersPresenter;
class EditController;
class PivotDrag;
class PivotHandle;
class ViewPlaneDrag;
class ViewerModel;
class VtkViewport;

class ViewportEditInput : public QObject {
  Q_OBJECT

 public:
  ViewportEditInput(VtkViewport& viewport, CentersPresenter& centers, EditController& edit,
                    ViewerModel& model, QObject* parent = nullptr);
  ~ViewportEditInput() override;

  const PivotHandle& pivotHandle() const { return *handle_; }
  // The paint tool's action on a center (mask_painter.h); false: nothing painted.
  void setPainter(std::function<bool(int center)> paintAt) { paintAt_ = std::move(paintAt); }
  // Which centers a paint stroke may reach: the drawn ones (center_visibility.h).
  void setPaintable(std::function<bool(int center)> paintable) {
    paintable_ = std::move(paintable);
  }

 private:
  bool press(int x, int y);
  void drag(int x, int y);
  void release(int x, int y);
  void hover(int x, int y);
  void updateHandle();
  int paintTarget(int x, int y) const;

  VtkViewport& viewport_;
  CentersPresenter& centers_;
  EditController& edit_;
  ViewerModel& model_;
  std::unique_ptr<PivotHandle> handle_;
  std::unique_ptr<ViewPlaneDrag> move_;
  std::unique_ptr<PivotDrag> turn_;
  std::function<bool(int)> paintAt_;
  std::function<bool(int)> paintable_;
  bool painting_ = false;
};

}  // namespace tvm
