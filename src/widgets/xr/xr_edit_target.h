#pragma once
// What a controller edits (Qt-free): the shown frame's centers and the edit document's calls
// a VR grab makes. The workstation's implementation (app/gui/vr_edit_target.h) goes through
// its EditController — commits on the worker, the window's undo and redo, the timeline's
// frame, the brush dock's radius; xr_document_target.h drives an EditDocument directly (tests
// and benches without a window).
#include "pipeline/edit/operation.h"
#include "pipeline/model/geometry.h"

namespace tvm {

class XrEditTarget {
 public:
  virtual ~XrEditTarget() = default;

  // The shown frame's centers (scene coordinates; while grabbing, as previewed). Empty when
  // there is nothing to edit.
  virtual Points centers() const = 0;
  // False while a job (a commit, a save) holds the document or nothing is open.
  virtual bool canEdit() const = 0;

  // A 6-DoF grab of `center` in the shown frame: one RigidEffector previewed live, committed
  // on release. False when refused (another drag is open, a job runs).
  virtual bool beginGrab(int center) = 0;
  virtual void updateGrab(const RigidEffector& motion) = 0;
  enum class Commit {
    None,     // the grab moved nothing: no step
    Done,     // committed on return
    Running,  // committing on a worker: the owner says when it is done
  };
  virtual Commit endGrab() = 0;
  virtual void cancelGrab() = 0;  // nothing changes

  // The center the brush is shown around (falloff colours), −1 for none.
  virtual void hover(int center) = 0;
  virtual void undo() = 0;
  virtual void redo() = 0;
  virtual void stepFrames(int step) = 0;             // ±1: the next or previous frame
  virtual void scaleBrushRadius(double factor) = 0;  // multiply the brush radius
};

}  // namespace tvm
