// A scripted controller grab through the real loader and the test runtime: the trigger
// grabs the center at the controller's tip, the controller moves by T and turns by R, the
// release commits — and the document is bit for bit what the desktop's drag of the same
// RigidEffector makes (and what replaying its edit log makes). A session lost mid-grab
// cancels the stroke: nothing changes. Plus grabMotion against closed forms.
#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTest>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "pipeline/edit/edit_log.h"
#include "widgets/sample_sequence.h"
#include "widgets/vtk_viewport.h"
#include "widgets/xr/xr_document_target.h"
#include "widgets/xr/xr_grab.h"
#include "widgets/xr/xr_presenter.h"
#include "widgets/xr/xr_test_environment.h"

namespace tvm {
namespace {

std::unique_ptr<EditDocument> sphereDocument() {
  test::SphereSequenceOptions options;
  options.frames = 3;
  options.centers = 12;
  return std::make_unique<EditDocument>(
      std::make_unique<EditSession>(test::makeSphereSequence(options)));
}

bool sameBits(const Points& a, const Points& b) {
  return a.rows() == b.rows() &&
         (a.size() == 0 ||
          std::memcmp(a.data(), b.data(), sizeof(float) * static_cast<size_t>(a.size())) == 0);
}

void expectSameDocument(const EditDocument& a, const EditDocument& b) {
  for (int f = 0; f < a.session().frameCount(); ++f) {
    EXPECT_TRUE(sameBits(a.session().vertices(f), b.session().vertices(f))) << "frame " << f;
    EXPECT_TRUE(sameBits(a.session().centers(f), b.session().centers(f))) << "frame " << f;
  }
  EXPECT_EQ(toJson(a.editLog()).dump(), toJson(b.editLog()).dump());
}

std::string number(float v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

// The controller: at the center from frame 0, trigger down at 10, moved by `t` and turned
// by `q` from 12 on, released at 18 (or the session lost at `lose`).
std::string grabScript(const Eigen::Vector3f& c, const Eigen::Vector3f& t,
                       const Eigen::Quaternionf& q, int lose = -1) {
  std::ostringstream s;
  s << "pose head 0 0 1.6 2 0 0 0 1\n";
  s << "pose right 0 " << number(c.x()) << " " << number(c.y()) << " " << number(c.z())
    << " 0 0 0 1\n";
  const Eigen::Vector3f p = c + t;
  s << "pose right 12 " << number(p.x()) << " " << number(p.y()) << " " << number(p.z()) << " "
    << number(q.x()) << " " << number(q.y()) << " " << number(q.z()) << " " << number(q.w())
    << "\n";
  s << "input right/trigger 10 1\ninput right/trigger 18 0\n";
  if (lose >= 0) s << "lose " << lose << "\n";
  return s.str();
}

struct VrRun {
  VtkViewport viewport;
  XrPresenter presenter{&viewport};
  XrDocumentTarget target;
  std::unique_ptr<XrGrab> grab;
  explicit VrRun(EditDocument& document) : target(document) {
    viewport.resize(200, 150);
    viewport.show();
    XrGrab::Callbacks callbacks;
    callbacks.pulse = [this](Hand h, float a, double s) { presenter.pulse(h, a, s); };
    grab = std::make_unique<XrGrab>(target, callbacks);
    presenter.setInputHandler([this](const XrInput& input) {
      Similarity placement = presenter.sceneToRoom();
      grab->onInput(input, placement);
      presenter.setSceneToRoom(placement);
    });
    QObject::connect(&presenter, &XrPresenter::ended, [this] { grab->cancel(); });
  }
};

const int kCenter = 3;

TEST(XrGrab, AControllerGrabEqualsTheDesktopDragOfTheSameRigidMove) {
  auto vr = sphereDocument();
  const Eigen::Vector3f c = vr->session().centers(0).row(kCenter).transpose();
  const Eigen::Vector3f t(0.25f, -0.125f, 0.375f);
  // The runtime reads the quaternion as text and normalizes it in float: do the same.
  const Eigen::Quaternionf turn =
      Eigen::Quaternionf(Eigen::AngleAxisf(0.6f, Eigen::Vector3f(0.3f, 1, 0.2f).normalized()));
  const Eigen::Quaternionf q =
      Eigen::Quaternionf(std::stof(number(turn.w())), std::stof(number(turn.x())),
                         std::stof(number(turn.y())), std::stof(number(turn.z())))
          .normalized();
  test::XrTestEnvironment environment(grabScript(c, t, q));
  VrRun run(*vr);
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&run.viewport));
  ASSERT_TRUE(run.presenter.start()) << run.presenter.message().toStdString();
  run.presenter.setSceneToRoom(Similarity{});  // scene units are room metres, unmoved
  QTRY_VERIFY_WITH_TIMEOUT(run.presenter.framesRendered() >= 24, 30000);
  run.presenter.stop();
  QTRY_VERIFY_WITH_TIMEOUT(!run.presenter.isActive(), 10000);
  ASSERT_EQ(vr->log().size(), 1u);
  const auto* op = std::get_if<RigidEffector>(&vr->log().front().operation);
  ASSERT_NE(op, nullptr) << describe(vr->log().front());
  EXPECT_EQ(op->center, kCenter);

  // The desktop: the same drag through the document's calls.
  auto desktop = sphereDocument();
  const Stroke still = desktop->strokeOf(0, RigidEffector{kCenter, {}, {}}, Brush{}, {});
  ASSERT_TRUE(desktop->beginDrag(still));
  desktop->updateDrag(RigidEffector{kCenter, q, (c + t) - c});
  ASSERT_TRUE(desktop->commitDrag());
  expectSameDocument(*vr, *desktop);
  // And the log replays to the same bytes (what `tvm edit --log` does).
  auto replayed = sphereDocument();
  replayed->replay(vr->editLog());
  expectSameDocument(*vr, *replayed);
  // One history: undo through the document restores the opened frames.
  vr->undo();
  auto opened = sphereDocument();
  EXPECT_TRUE(sameBits(vr->session().vertices(0), opened->session().vertices(0)));

  std::ifstream haptics((environment.output() + "/haptics.log").toStdString());
  int pulses = 0;
  for (std::string line; std::getline(haptics, line);)
    pulses += line.find("/user/hand/right") != std::string::npos;
  EXPECT_EQ(pulses, 2);  // on grab and on commit
  EXPECT_EQ(environment.validationReport(), "");
}

TEST(XrGrab, ASessionLostMidGrabCancelsTheStroke) {
  auto vr = sphereDocument();
  const Eigen::Vector3f c = vr->session().centers(0).row(kCenter).transpose();
  test::XrTestEnvironment environment(
      grabScript(c, Eigen::Vector3f(0.3f, 0, 0), Eigen::Quaternionf::Identity(), 15));
  VrRun run(*vr);
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&run.viewport));
  QSignalSpy ended(&run.presenter, &XrPresenter::ended);
  ASSERT_TRUE(run.presenter.start()) << run.presenter.message().toStdString();
  run.presenter.setSceneToRoom(Similarity{});
  QTRY_VERIFY_WITH_TIMEOUT(ended.count() == 1, 30000);
  EXPECT_TRUE(ended.at(0).at(0).toBool());  // lost
  EXPECT_FALSE(run.presenter.isActive());
  EXPECT_FALSE(vr->isDragging());
  EXPECT_FALSE(vr->hasEdits());
  auto opened = sphereDocument();
  for (int f = 0; f < 3; ++f)
    EXPECT_TRUE(sameBits(vr->session().vertices(f), opened->session().vertices(f)));
}

TEST(XrGrabMotion, ClosedFormsInAScaledTurnedScene) {
  // A scene in millimetres turned 90° about +y: a controller moving +x by 0.1 m in the room
  // moves the center by 100 scene units along the scene's −z... (room +x = scene R⁻¹ x).
  Similarity place;
  place.scale = 0.001;
  place.rotation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY());
  place.translation = {0, 0, -1};
  const Eigen::Vector3f c(10, 900, 20);
  RigidPose start;
  start.position = place.apply(c.cast<double>());
  RigidPose moved = start;
  moved.position += Eigen::Vector3d(0.1, 0, 0);
  const RigidEffector shift = grabMotion(7, c, start, moved, place);
  EXPECT_EQ(shift.center, 7);
  EXPECT_TRUE(shift.translation.isApprox(Eigen::Vector3f(0, 0, 100), 1e-4f))
      << shift.translation.transpose();
  EXPECT_TRUE(shift.rotation.isApprox(Eigen::Quaternionf::Identity()));
  // Turning the hand about the room's +x, with the center 0.2 m ahead of the grip along −z:
  // the center swings about the grip; in the scene the turn is about R⁻¹ x = +z.
  RigidPose grip;
  grip.position = start.position + Eigen::Vector3d(0, 0, 0.2);
  RigidPose turned = grip;
  turned.orientation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX());
  const RigidEffector swing = grabMotion(7, c, grip, turned, place);
  const Eigen::AngleAxisf aa(swing.rotation);
  EXPECT_NEAR(aa.angle(), M_PI / 2, 1e-5);
  EXPECT_TRUE(aa.axis().isApprox(Eigen::Vector3f(0, 0, 1), 1e-5f)) << aa.axis().transpose();
  // In the room the center goes from grip + (0,0,−0.2) to grip + (0, 0.2, 0) (x-turn of −z).
  const Eigen::Vector3d expectedRoom = grip.position + Eigen::Vector3d(0, 0.2, 0);
  const Eigen::Vector3d got = place.apply((c + swing.translation).cast<double>());
  EXPECT_TRUE(got.isApprox(expectedRoom, 1e-6)) << got.transpose();
}

}  // namespace
}  // namespace tvm
