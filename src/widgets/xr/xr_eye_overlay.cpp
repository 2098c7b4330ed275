#include "widgets/xr/xr_eye_overlay.h"

#include <vtkActor.h>
#include <vtkConeSource.h>
#include <vtkCubeSource.h>
#include <vtkLineSource.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkVectorText.h>

#include <algorithm>

namespace tvm {

namespace {

vtkSmartPointer<vtkActor> actorOf(vtkAlgorithm* source, const double colour[3], bool lit) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  // Flat colours the eye can read at a glance (and the tests can look for).
  actor->GetProperty()->SetLighting(lit);
  actor->PickableOff();
  actor->VisibilityOff();
  return actor;
}

}  // namespace

XrEyeOverlay::XrEyeOverlay(vtkRenderer* renderer) : renderer_(renderer) {
  const double body[3] = {0.8, 0.8, 0.85};
  for (Controller& c : hands_) {
    // The tip at the aim pose's origin, the body behind it along +z (the aim is −z).
    c.cone = vtkSmartPointer<vtkConeSource>::New();
    c.cone->SetHeight(0.1);
    c.cone->SetRadius(0.02);
    c.cone->SetResolution(16);
    c.cone->SetDirection(0, 0, -1);
    c.cone->SetCenter(0, 0, 0.05);
    c.line = vtkSmartPointer<vtkLineSource>::New();
    c.line->SetPoint1(0, 0, 0);
    c.line->SetPoint2(0, 0, -kDefaultRayMetres);
    c.model = actorOf(c.cone, body, true);
    c.ray = actorOf(c.line, kRayColour, false);
    c.ray->GetProperty()->SetLineWidth(2);
    renderer_->AddActor(c.model);
    renderer_->AddActor(c.ray);
  }
  vtkNew<vtkCubeSource> track;
  track->SetBounds(-kBarWidth / 2, kBarWidth / 2, -kBarHeight / 2, kBarHeight / 2, -0.004, 0);
  fill_ = vtkSmartPointer<vtkCubeSource>::New();
  track_ = actorOf(track, kBarTrackColour, false);
  fillActor_ = actorOf(fill_, kBarFillColour, false);
  renderer_->AddActor(track_);
  renderer_->AddActor(fillActor_);
  // vtkVectorText's letters are one unit tall from a baseline at y = 0, starting at x = 0.
  text_ = vtkSmartPointer<vtkVectorText>::New();
  vtkNew<vtkTransform> size;
  size->Translate(-kBarWidth / 2, kBarHeight / 2 + kLabelGap, 0.001);
  size->Scale(kLabelHeight, kLabelHeight, kLabelHeight);
  vtkNew<vtkTransformPolyDataFilter> sized;
  sized->SetTransform(size);
  sized->SetInputConnection(text_->GetOutputPort());
  labelActor_ = actorOf(sized, kLabelColour, false);
  renderer_->AddActor(labelActor_);
}

XrEyeOverlay::~XrEyeOverlay() {
  for (Controller& c : hands_) {
    renderer_->RemoveActor(c.model);
    renderer_->RemoveActor(c.ray);
  }
  renderer_->RemoveActor(track_);
  renderer_->RemoveActor(fillActor_);
  renderer_->RemoveActor(labelActor_);
}

void XrEyeOverlay::place(vtkActor* actor, const Similarity& roomToScene, const RigidPose& pose) {
  Eigen::Matrix4d poseMatrix = Eigen::Matrix4d::Identity();
  poseMatrix.topLeftCorner<3, 3>() = pose.orientation.normalized().toRotationMatrix();
  poseMatrix.topRightCorner<3, 1>() = pose.position;
  const Eigen::Matrix4d m = roomToScene.matrix() * poseMatrix;
  vtkNew<vtkMatrix4x4> matrix;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      matrix->SetElement(r, c, m(r, c));
  actor->SetUserMatrix(matrix);
}

void XrEyeOverlay::update(const XrInput* input, const RigidPose& head,
                          const Similarity& sceneToRoom) {
  const Similarity roomToScene = sceneToRoom.inverse();
  for (int h = 0; h < 2; ++h) {
    Controller& c = hands_[h];
    c.shown = input && input->hands[h].tracked;
    if (!c.shown) continue;
    place(c.model, roomToScene, input->hands[h].aim);
    place(c.ray, roomToScene, input->hands[h].aim);
    c.line->SetPoint2(0, 0, -c.rayMetres);
  }
  barPlaced_ = progress_.has_value();
  if (!barPlaced_) return;
  RigidPose bar = head;
  bar.position = head.apply(Eigen::Vector3d(0, -kBarBelow, -kBarAhead));
  place(track_, roomToScene, bar);
  place(fillActor_, roomToScene, bar);
  place(labelActor_, roomToScene, bar);
  // The fill grows from the bar's left end, a little in front of the track.
  const double left = -kBarWidth / 2, width = kBarWidth * std::clamp(*progress_, 0.0, 1.0);
  fill_->SetBounds(left, left + std::max(width, 1e-4), -kBarHeight / 2, kBarHeight / 2, 0, 0.002);
}

void XrEyeOverlay::setRayLength(Hand hand, double metres) {
  hands_[static_cast<int>(hand)].rayMetres = std::max(metres, 0.0);
}

void XrEyeOverlay::setProgress(std::optional<double> fraction) {
  progress_ = fraction;
}

void XrEyeOverlay::setProgressLabel(const std::string& text) {
  if (text == label_) return;
  label_ = text;
  text_->SetText(text.empty() ? " " : text.c_str());  // VTK's text source wants some text
}

void XrEyeOverlay::setDrawing(bool drawing) {
  for (Controller& c : hands_) {
    c.model->SetVisibility(drawing && c.shown);
    c.ray->SetVisibility(drawing && c.shown && c.rayMetres > 0);
  }
  track_->SetVisibility(drawing && barPlaced_);
  fillActor_->SetVisibility(drawing && barPlaced_);
  labelActor_->SetVisibility(drawing && barPlaced_ && !label_.empty());
}

}  // namespace tvm
