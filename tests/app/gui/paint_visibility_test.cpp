// A paint stroke reaches only centers the user sees: none with the centers overlay hidden
// (also not once it is hidden in the middle of a drag), none inside a body drawn opaque,
// while a center outside it is painted as before; a see-through mesh hides nothing; the
// line-of-sight index follows the shown frame (another frame, frames replaced after an edit).
#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <QAction>
#include <algorithm>
#include <cmath>
#include <memory>

#include "app/gui/edit_controller.h"
#include "app/gui/paint_fixture.h"
#include "app/gui/view_actions.h"
#include "widgets/brush_presenter.h"

namespace tvm {
namespace {

class PaintVisibilityTest : public test::PaintFixture {
 protected:
  void TearDown() override {
    // The mesh mode is a kept setting: the next test gets the default back.
    window_.findChild<ViewActions*>("viewActions")
        ->modeAction(ViewActions::MeshMode::Transparent)
        ->trigger();
    PaintFixture::TearDown();
  }
  std::vector<int32_t> locked() { return edit().brushSettings().brush.locked; }
  void lockWithRadiusZero() {
    pressToolKey(Qt::Key_P);
    panel().setMode(PaintMode::Lock);
    panel().findChild<QDoubleSpinBox*>("paintRadius")->setValue(0.0);
  }
};

TEST_F(PaintVisibilityTest, NothingIsPaintedWhileTheCentersAreHidden) {
  openSpheres();
  lockWithRadiusZero();
  const int k = frontCenter();
  const int m = pickableNeighbour(k);
  ASSERT_GE(m, 0);
  window_.model().setCentersVisible(false);  // the toolbar's Centers box
  click(k);
  const QPointF beside = screenPosition(k) + QPointF(8, 0);
  sendMouse(QEvent::MouseButtonPress, beside, Qt::LeftButton, Qt::LeftButton);
  sendMouse(QEvent::MouseButtonRelease, beside, Qt::NoButton, Qt::LeftButton);
  EXPECT_TRUE(locked().empty());

  // A drag begun on a shown center stops painting when the centers are hidden.
  window_.model().setCentersVisible(true);
  sendMouse(QEvent::MouseButtonPress, screenPosition(k), Qt::LeftButton, Qt::LeftButton);
  EXPECT_EQ(locked(), std::vector<int32_t>{k});
  window_.model().setCentersVisible(false);
  sendMouse(QEvent::MouseMove, screenPosition(m), Qt::LeftButton);
  sendMouse(QEvent::MouseButtonRelease, screenPosition(m), Qt::NoButton, Qt::LeftButton);
  EXPECT_EQ(locked(), std::vector<int32_t>{k});
  window_.model().setCentersVisible(true);
}

TEST_F(PaintVisibilityTest, AnOpaqueMeshHidesTheCentersInsideIt) {
  // The sphere of radius 1 holds every center (on a sphere of 0.5); the one nearest the
  // camera is moved out to 1.6, in every frame, so it is drawn in front of the surface.
  openSpheres();
  const int k = frontCenter();
  Sequence pushed = sequence_;
  for (size_t f = 0; f < pushed.frames.size(); ++f) {
    const Eigen::RowVector3f middle = pushed.frames[f].vertices.colwise().mean();
    Points& centers = *pushed.frames[f].centers;
    centers.row(k) = middle + 1.6f * (centers.row(k) - middle).normalized();
  }
  sequence_ = pushed;
  open(sequence_, "pushed");
  window_.model().setMeshOpacity(0.0);
  ASSERT_EQ(frontCenter(), k);
  // Brute force: the line of sight to k misses the unit sphere; every other center is inside.
  double position[3];
  viewport().renderer()->GetActiveCamera()->GetPosition(position);
  const Eigen::Vector3d eye(position[0], position[1], position[2]);
  const Eigen::Vector3d middle =
      sequence_.frames[0].vertices.colwise().mean().transpose().cast<double>();
  const Points& centers = *sequence_.frames[0].centers;
  const Eigen::Vector3d target = centers.row(k).transpose().cast<double>();
  const double t =
      std::clamp((middle - eye).dot(target - eye) / (target - eye).squaredNorm(), 0.0, 1.0);
  ASSERT_GT((eye + t * (target - eye) - middle).norm(), 1.0);
  // The inside centers far enough from k on screen that a click there cannot reach it.
  std::vector<int> inside;
  for (int i = 0; i < centers.rows(); ++i) {
    if (i == k) continue;
    ASSERT_LT((centers.row(i).transpose().cast<double>() - middle).norm(), 0.95);
    const QPointF d = screenPosition(i) - screenPosition(k);
    if (std::hypot(d.x(), d.y()) > 30.0) inside.push_back(i);
  }
  ASSERT_GE(inside.size(), 20u);

  lockWithRadiusZero();
  window_.findChild<ViewActions*>("viewActions")
      ->modeAction(ViewActions::MeshMode::Opaque)
      ->trigger();
  viewport().grabViewport();
  // Hovering a hidden center shows no paint radius around it.
  sendMouse(QEvent::MouseMove, screenPosition(inside.front()), Qt::NoButton);
  EXPECT_EQ(edit().input().hoveredCenter(), -1);
  EXPECT_FALSE(window_.brushPresenter().radiusVisible());
  for (const int i : inside)
    click(i);
  EXPECT_TRUE(locked().empty()) << locked().size() << " hidden centers painted";
  click(k);
  EXPECT_EQ(locked(), std::vector<int32_t>{k});
  sendMouse(QEvent::MouseMove, screenPosition(k), Qt::NoButton);
  EXPECT_EQ(edit().input().hoveredCenter(), k);

  // See-through, the same click paints the inside center.
  window_.findChild<ViewActions*>("viewActions")
      ->modeAction(ViewActions::MeshMode::Transparent)
      ->trigger();
  const int j = pickableNeighbour(k);
  ASSERT_GE(j, 0);
  click(j);
  const std::vector<int32_t> now = locked();
  EXPECT_EQ(std::count(now.begin(), now.end(), j), 1);
  EXPECT_TRUE(errors_.isEmpty()) << errors_.join("; ").toStdString();
}

// The occlusion test indexes the shown frame's triangles once (surface_segment_index.h):
// showing another frame, or frames replaced in place, must not keep the old frame's index.
// Frame 1 has frame 0's centers but its mesh moved far behind them, so nothing hides them.
TEST_F(PaintVisibilityTest, TheOcclusionFollowsTheShownFrame) {
  openSpheres();
  double position[3];
  viewport().renderer()->GetActiveCamera()->GetPosition(position);
  const Eigen::Vector3f eye = Eigen::Vector3d(position[0], position[1], position[2]).cast<float>();
  Sequence moved = sequence_;
  const Eigen::RowVector3f middle = sequence_.frames[0].vertices.colwise().mean();
  const Eigen::RowVector3f away = 10.0f * (middle - eye.transpose()).normalized();
  moved.frames[1].vertices = sequence_.frames[0].vertices.rowwise() + away;
  moved.frames[1].centers = sequence_.frames[0].centers;
  open(moved, "moved");
  window_.model().setMeshOpacity(0.0);
  lockWithRadiusZero();
  window_.findChild<ViewActions*>("viewActions")
      ->modeAction(ViewActions::MeshMode::Opaque)
      ->trigger();
  viewport().grabViewport();
  // A center inside the sphere that the picker finds at its own screen position.
  int inside = -1;
  for (int i = 0; i < 60 && inside < 0; ++i) {
    const QPointF at = screenPosition(i);
    if (window_.centersPresenter().pick(
            static_cast<int>(std::lround(at.x())),
            viewport().height() - 1 - static_cast<int>(std::lround(at.y()))) == i)
      inside = i;
  }
  ASSERT_GE(inside, 0);
  const QPointF at = screenPosition(inside);
  auto hoverIt = [&] {
    viewport().grabViewport();
    sendMouse(QEvent::MouseMove, QPointF(3, 3), Qt::NoButton);
    sendMouse(QEvent::MouseMove, at, Qt::NoButton);
    return edit().input().hoveredCenter();
  };
  EXPECT_EQ(hoverIt(), -1);  // frame 0: inside the opaque sphere
  window_.model().setCurrentFrame(1);
  EXPECT_EQ(screenPosition(inside), at);
  EXPECT_EQ(hoverIt(), inside);  // frame 1: the sphere is far behind it
  // Frame 1's mesh back around the centers, replaced as an edit replaces frames.
  Sequence restored = moved;
  restored.frames[1].vertices = sequence_.frames[0].vertices;
  window_.model().replaceFrames(std::make_shared<const Sequence>(restored));
  EXPECT_EQ(hoverIt(), -1);
  EXPECT_TRUE(errors_.isEmpty()) << errors_.join("; ").toStdString();
}

}  // namespace
}  // namespace tvm
