#pragma once
// What the eyes see beyond the scene: a controller model (a cone, its tip at the aim pose,
// pointing along the aim) and its ray per tracked hand, and a progress bar floating below the
// line of sight while a job runs, its label (what runs, how far) on top of it in 3D letters. Plain
// VTK actors in the viewport's renderer, kept hidden except while the eyes are drawn, so the
// desktop never shows them. Room geometry (metres) drawn in scene coordinates: each actor's matrix
// is sceneToRoom⁻¹ ∘ its pose in the room.
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <optional>
#include <string>

#include "widgets/xr/xr_input.h"

class vtkActor;
class vtkConeSource;
class vtkCubeSource;
class vtkLineSource;
class vtkVectorText;

namespace tvm {

class XrEyeOverlay {
 public:
  explicit XrEyeOverlay(vtkRenderer* renderer);
  ~XrEyeOverlay();
  XrEyeOverlay(const XrEyeOverlay&) = delete;
  XrEyeOverlay& operator=(const XrEyeOverlay&) = delete;

  // Where things are this frame; `input` null without input focus (no controllers drawn).
  void update(const XrInput* input, const RigidPose& head, const Similarity& sceneToRoom);
  // The ray's length from the tip (metres), e.g. up to the center it points at.
  void setRayLength(Hand hand, double metres);
  // A fraction 0 … 1 shows the bar; none hides it.
  void setProgress(std::optional<double> fraction);
  const std::optional<double>& progress() const { return progress_; }
  // The words over the bar (e.g. "Editing 40 %"); shown only with the bar.
  void setProgressLabel(const std::string& text);
  const std::string& progressLabel() const { return label_; }
  // Shows what update() placed while the eyes are drawn, and hides it all again after.
  void setDrawing(bool drawing);

  // Where the bar floats in the head's frame (metres), its size, and the colours (linear
  // RGB, unlit) the tests look for.
  static constexpr double kBarAhead = 0.6, kBarBelow = 0.12, kBarWidth = 0.3, kBarHeight = 0.04;
  static constexpr double kRayColour[3] = {0.0, 0.9, 1.0};
  static constexpr double kBarFillColour[3] = {0.1, 0.9, 0.2};
  static constexpr double kBarTrackColour[3] = {0.25, 0.25, 0.25};
  static constexpr double kDefaultRayMetres = 2.0;
  // The label's letters: their height, the gap between their baseline and the bar's top
  // (metres), from the bar's left end; unlit, in their own colour.
  static constexpr double kLabelHeight = 0.025, kLabelGap = 0.01;
  static constexpr double kLabelColour[3] = {1.0, 0.8, 0.1};

 private:
  struct Controller {
    vtkSmartPointer<vtkConeSource> cone;
    vtkSmartPointer<vtkLineSource> line;
    vtkSmartPointer<vtkActor> model, ray;
    bool shown = false;
    double rayMetres = kDefaultRayMetres;
  };
  void place(vtkActor* actor, const Similarity& roomToScene, const RigidPose& pose);

  vtkSmartPointer<vtkRenderer> renderer_;  // kept: the viewport may go first
  Controller hands_[2];
  vtkSmartPointer<vtkCubeSource> fill_;
  vtkSmartPointer<vtkActor> track_, fillActor_;
  vtkSmartPointer<vtkVectorText> text_;
  vtkSmartPointer<vtkActor> labelActor_;
  std::optional<double> progress_;
  std::string label_;
  bool barPlaced_ = false;
};

}  // namespace tvm
