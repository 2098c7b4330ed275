#pragma once
// The input side of editing, the same for the mouse, a pen and a VR controller: the tool,
// the hovered center, and the document's drag in progress (pipeline/edit/edit_document.h)
// driven as the tool says — a move drags a translation, rotate and scale turn and scale
// about the pivot, a controller's grab moves a center rigidly, and the paint tool's drag
// paints the mask as one step. It owns the tool and the hover; the drag itself is the
// document's. The EditController hands it the document and commits what a drag ends with.
#include <QObject>
#include <QString>
#include <functional>

#include "pipeline/edit/edit_document.h"
#include "widgets/edit_tool.h"

namespace tvm {

class EditController;
class ViewerModel;

class EditInput : public QObject {
  Q_OBJECT

 public:
  EditInput(EditController& edit, ViewerModel& model, QObject* parent = nullptr);

  // The document the drags go to, set by the controller; null (a new sequence) also clears
  // the hover.
  void setDocument(EditDocument* document);

  EditTool tool() const { return tool_; }
  void setTool(EditTool tool);
  // Centers by index (the same body part in every frame); −1 for none.
  void setHoveredCenter(int center);
  int hoveredCenter() const { return hovered_; }
  // The center the brush is shown around: the dragged one, else the hovered one.
  int focusCenter() const { return isDragging() ? dragCenter() : hovered_; }

  // Dragging in the current frame with the current tool. beginDrag selects `center` (the
  // moved center, or the pivot) and is refused when editing is off; dragTo / dragRotate /
  // dragScale preview the current frame with the stroke so far; endDrag commits the stroke
  // to every frame on the worker (and ends a paint drag).
  bool beginDrag(int center);
  void dragTo(const Eigen::Vector3f& translation);            // move tool (world)
  void dragRotate(const Eigen::Vector3f& axis, float angle);  // rotate tool (radians)
  void dragScale(float factor);                               // scale tool
  void endDrag();
  // A VR controller's 6-DoF grab of `center` in the current frame, whatever the tool: a
  // RigidEffector drag that dragRigid previews and endDrag commits as any other.
  bool beginGrab(int center);
  void dragRigid(const RigidEffector& motion);
  // Drops the drag and its preview without committing (the frame changed under it).
  void cancelDrag();
  bool isDragging() const { return document_ && document_->isDragging(); }
  int dragCenter() const;
  Eigen::Vector3f dragTranslation() const;
  // The dragged frame as previewed (valid after previewChanged(), while dragging).
  const Points& previewVertices() const { return document_->previewVertices(); }
  const Points& previewCenters() const { return document_->previewCenters(); }

  // The paint tool's drag: `mask` replaces the document's live, and the whole drag (until
  // endDrag) is one undo step named `label` ("Paint weights 0.5"). False when the mask
  // cannot be painted now.
  bool paint(PaintMask mask, const QString& label);
  bool isPainting() const { return document_ && document_->isPainting(); }

 signals:
  void toolChanged(tvm::EditTool tool);
  void hoverChanged(int center);
  void previewChanged();
  void dragEnded();
  // The preview is gone without a commit: the frames are as before the drag.
  void previewDropped();
  // A paint drag began or ended (undo is off meanwhile), or changed the mask.
  void paintingChanged();
  void maskPainted();
  void errorOccurred(const QString& message);

 private:
  bool startDrag(int center, Operation operation);
  void updateDrag(Operation operation);

  EditController& edit_;
  ViewerModel& model_;
  EditDocument* document_ = nullptr;
  EditTool tool_ = EditTool::Move;
  int hovered_ = -1;
};

}  // namespace tvm
