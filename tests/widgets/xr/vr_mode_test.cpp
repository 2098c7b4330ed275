// VR mode in the real main window, end to end through the real loader and the test runtime
// under the core validation layer: the center at the controller's tip is hovered (the falloff
// colours show around it); a scripted trigger grab moving the controller by T and
// turning it by R previews live (the desktop viewport shows it), its release commits on the
// window's worker with the progress bar in the headset and a pulse when it is done, and the
// document is then bit for bit what `tvm edit --rigid` makes of the same folder; the A button
// undoes it through the window's own history; the thumbstick steps the timeline's frame and
// scales the brush dock's radius, its click recentres; a session lost mid-grab cancels the
// stroke.
#include <gtest/gtest.h>

#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <QAction>
#include <QDoubleSpinBox>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "app/gui/edit_autosave.h"
#include "app/gui/edit_controller.h"
#include "app/gui/edit_input.h"
#include "app/gui/main_window.h"
#include "app/gui/vr_mode.h"
#include "pipeline/formats/sequence_loader.h"
#include "support/run_command.h"
#include "support/test_paths.h"
#include "widgets/brush_panel.h"
#include "widgets/centers_presenter.h"
#include "widgets/mesh_presenter.h"
#include "widgets/sample_sequence.h"
#include "widgets/timeline_widget.h"
#include "widgets/vtk_viewport.h"
#include "widgets/xr/xr_eye_overlay.h"
#include "widgets/xr/xr_grab.h"
#include "widgets/xr/xr_presenter.h"
#include "widgets/xr/xr_test_environment.h"

namespace tvm {
namespace {

bool sameBits(const Points& a, const Points& b) {
  return a.rows() == b.rows() &&
         std::memcmp(a.data(), b.data(), sizeof(float) * static_cast<size_t>(a.size())) == 0;
}

std::string number(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::string floatText(float v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

const double kFov[2][4] = {{-0.90, 0.70, 0.75, -0.85}, {-0.70, 0.90, 0.75, -0.85}};
const Eigen::Vector3d kHead(0, 1.6, 2);
constexpr double kPeriod = 0.011111111;  // the test runtime's display period, seconds

// Where a room point lands in eye `i`'s image (160 × 120), the head at kHead looking along −z
// with the eyes 0.064 m apart: from the frustum's tangents.
Eigen::Vector2d expectedPixel(int i, const Eigen::Vector3d& room) {
  const Eigen::Vector3d eye = kHead + Eigen::Vector3d(i == 0 ? -0.032 : 0.032, 0, 0);
  const Eigen::Vector3d d = room - eye;
  const double tx = d.x() / -d.z(), ty = d.y() / -d.z();
  const double l = std::tan(kFov[i][0]), r = std::tan(kFov[i][1]);
  const double u = std::tan(kFov[i][2]), b = std::tan(kFov[i][3]);
  return {(tx - l) / (r - l) * 160, (u - ty) / (u - b) * 120};
}

// An angle about +y whose float quaternion is unit to the last bit: the runtime normalizes
// the scripted one, and `tvm edit --rigid` builds the same one from its degrees unchanged.
int unitQuaternionDegrees() {
  for (int d = 20; d < 60; ++d) {
    const Eigen::Quaternionf q(Eigen::AngleAxisf(
        static_cast<float>(d * 3.14159265358979323846 / 180.0), Eigen::Vector3f::UnitY()));
    const Eigen::Quaternionf n = q.normalized();
    if (std::memcmp(q.coeffs().data(), n.coeffs().data(), sizeof(float) * 4) == 0) return d;
  }
  return -1;
}

Eigen::Quaternionf turnOf(int degrees) {
  return Eigen::Quaternionf(Eigen::AngleAxisf(
      static_cast<float>(degrees * 3.14159265358979323846 / 180.0), Eigen::Vector3f::UnitY()));
}

struct Grab {
  Eigen::Vector3f c, moved;  // the center, and where the controller takes it
  Eigen::Quaternionf turn;
  int lose = -1;
};

// The controller at the center from frame 0, trigger down at 10, moved and turned from 12,
// released at 18; A pressed at 70; the stick right at 90, up (0.5) from 110 to 140, clicked
// (recentre) at 150; the runtime leaves at 170 (or the session is lost at `lose`).
std::string script(const Grab& g) {
  std::ostringstream s;
  s << "resolution 160 120\neye_distance 0.064\n";
  for (int i = 0; i < 2; ++i)
    s << "fov " << i << " " << kFov[i][0] << " " << kFov[i][1] << " " << kFov[i][2] << " "
      << kFov[i][3] << "\n";
  s << "pose head 0 0 1.6 2 0 0 0 1\n";
  s << "pose right 0 " << floatText(g.c.x()) << " " << floatText(g.c.y()) << " "
    << floatText(g.c.z()) << " 0 0 0 1\n";
  s << "pose right 12 " << floatText(g.moved.x()) << " " << floatText(g.moved.y()) << " "
    << floatText(g.moved.z()) << " " << floatText(g.turn.x()) << " " << floatText(g.turn.y()) << " "
    << floatText(g.turn.z()) << " " << floatText(g.turn.w()) << "\n";
  s << "input right/trigger 10 1\ninput right/trigger 18 0\n";
  if (g.lose >= 0) {
    s << "lose " << g.lose << "\n";
    return s.str();
  }
  s << "input right/a 70 1\ninput right/a 74 0\n";
  s << "input right/thumbstick 90 1 0\ninput right/thumbstick 93 0 0\n";
  s << "input right/thumbstick 110 0 0.5\ninput right/thumbstick 140 0 0\n";
  s << "input right/thumbstick/click 150 1\ninput right/thumbstick/click 153 0\n";
  s << "exit 170\n";
  return s.str();
}

class VrModeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    test::SphereSequenceOptions options;
    options.frames = 4;
    options.centers = 12;
    folder_ = scratch_ / "spheres";
    test::writeSequenceFolder(test::makeSphereSequence(options), folder_);
    window_.setErrorReporter([this](const QString&, const QString& m) { errors_ << m; });
    window_.setUnsavedChangesHook([] { return MainWindow::UnsavedAnswer::Discard; });
    window_.findChild<EditAutosave*>("autosave")->setRecoveryHook([](const QString&, int) {
      return false;
    });
    window_.resize(800, 600);
    window_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window_));
    QSignalSpy loaded(&window_, &MainWindow::sequenceLoaded);
    ASSERT_TRUE(window_.openFolder(path(folder_)));
    ASSERT_TRUE(loaded.wait(20000));
    edit().jobs().waitUntilPrepared();
    ASSERT_TRUE(window_.waitUntilReady());
    ASSERT_TRUE(edit().hasSession());
  }
  void TearDown() override {
    removeAutosave(path(folder_));
    removeMask(path(folder_));
  }
  static QString path(const std::filesystem::path& p) { return QString::fromStdString(p.string()); }
  EditController& edit() { return window_.editController(); }
  // Starts VR mode with the scene unmoved in the room (scene units are metres there).
  void start(VrMode& vr) {
    ASSERT_TRUE(vr.setOn(true)) << vr.presenter().message().toStdString();
    vr.presenter().setSceneToRoom(Similarity{});
  }

  test::ScratchDir scratch_;
  std::filesystem::path folder_;
  MainWindow window_;
  QStringList errors_;
};

constexpr int kCenter = 3;

// What the window does while VR runs: previews (and whether the desktop showed them), the
// jobs, the frames once committed and once undone, the progress bar and the hover per frame.
struct Recording {
  int previews = 0, previewsShownOnDesktop = 0;
  std::vector<EditJobs::Job> jobs;
  std::vector<Points> committedVertices, committedCenters, undoneVertices;
  int committedAt = -1;                         // XR frames rendered by then
  std::vector<std::optional<double>> progress;  // per rendered frame
  std::vector<std::string> labels;              // the bar's label, per rendered frame
  int hoverShown = 0;  // frames with the pointed-at center hovered, its falloff colours shown
  QObject context;     // the connections end with the recording

  Recording(MainWindow& window, VrMode& vr) {
    EditController& edit = window.editController();
    QObject::connect(&edit.input(), &EditInput::previewChanged, &context, [this, &window, &edit] {
      ++previews;
      const Points& p = edit.input().previewVertices();
      vtkPoints* shown = window.meshPresenter().polyData()->GetPoints();
      if (!shown || shown->GetNumberOfPoints() != p.rows()) return;
      for (Eigen::Index v = 0; v < p.rows(); ++v)
        for (int k = 0; k < 3; ++k)
          if (static_cast<float>(shown->GetPoint(v)[k]) != p(v, k)) return;
      ++previewsShownOnDesktop;
    });
    QObject::connect(&edit.jobs(), &EditJobs::busyChanged, &context, [this, &edit](bool busy) {
      if (busy) jobs.push_back(edit.jobs().running());
    });
    QObject::connect(&edit, &EditController::committed, &context, [this, &edit, &vr] {
      committedVertices = frames(*edit.session(), false);
      committedCenters = frames(*edit.session(), true);
      committedAt = vr.presenter().framesRendered();
    });
    QObject::connect(&edit, &EditController::historyMoved, &context, [this, &edit](bool back) {
      if (back) undoneVertices = frames(*edit.session(), false);
    });
    QObject::connect(&vr.presenter(), &XrPresenter::frameRendered, &context,
                     [this, &window, &edit, &vr] {
                       progress.push_back(vr.presenter().overlay().progress());
                       labels.push_back(vr.presenter().overlay().progressLabel());
                       if (edit.input().hoveredCenter() == kCenter &&
                           window.centersPresenter().activeQuantity() == "falloff")
                         ++hoverShown;
                     });
  }
  static std::vector<Points> frames(const EditSession& s, bool centers) {
    std::vector<Points> out;
    for (int f = 0; f < s.frameCount(); ++f)
      out.push_back(centers ? s.centers(f) : s.vertices(f));
    return out;
  }
};

// The frames rendered after the commit with the bar full, each checked in both eyes: green at
// the bar's left part, where the head's pose puts it.
int fullBarFrames(const test::XrTestEnvironment& environment, const Recording& seen) {
  const int first = environment.submittedFrames().front();
  int frames = 0;
  for (size_t k = 0; k < seen.progress.size(); ++k) {
    const auto& shown = seen.progress[k];
    if (!shown || *shown < 1.0 || static_cast<int>(k) < seen.committedAt) continue;
    EXPECT_EQ(seen.labels[k], "Editing: done") << "frame " << k;
    for (int i = 0; i < 2; ++i) {
      const QImage eye(environment.eyeImage(first + static_cast<int>(k), i));
      const Eigen::Vector2d p = expectedPixel(
          i, kHead + Eigen::Vector3d(-0.35 * XrEyeOverlay::kBarWidth, -XrEyeOverlay::kBarBelow,
                                     -XrEyeOverlay::kBarAhead));
      const QColor c = eye.pixelColor(QPoint(int(p.x()), int(p.y())));
      EXPECT_TRUE(c.green() > 150 && c.green() > c.red() + 80 && c.green() > c.blue() + 80)
          << "frame " << first + k << " eye " << i << ": " << c.name().toStdString();
    }
    ++frames;
  }
  return frames;
}

int rightHandPulses(const test::XrTestEnvironment& environment) {
  std::ifstream haptics((environment.output() + "/haptics.log").toStdString());
  int pulses = 0;
  for (std::string line; std::getline(haptics, line);)
    pulses += line.find("/user/hand/right") != std::string::npos;
  return pulses;
}

// `tvm edit --rigid` of the grab on `folder` into `out`, with the window's brush and surface.
test::CommandResult tvmEditRigid(const std::filesystem::path& folder,
                                 const std::filesystem::path& out, const Eigen::Vector3f& t,
                                 int degrees, double radius) {
  return test::runCommand({TVM_CLI,
                           "edit",
                           folder.string(),
                           "--rigid",
                           std::to_string(kCenter),
                           "0",
                           floatText(t.x()),
                           floatText(t.y()),
                           floatText(t.z()),
                           "0",
                           "1",
                           "0",
                           std::to_string(degrees),
                           "--radius",
                           number(radius),
                           "--surface-neighbors",
                           "0",
                           "--out",
                           out.string(),
                           "--quiet"});
}

TEST_F(VrModeTest, AGrabInTheWindowEqualsTvmEditRigidAndTheButtonsDriveTheWindow) {
  const int degrees = unitQuaternionDegrees();
  ASSERT_GT(degrees, 0);
  Grab g;
  g.c = window_.model().frame()->centers->row(kCenter).transpose();
  g.moved = g.c + Eigen::Vector3f(0.25f, -0.125f, 0.375f);
  g.turn = turnOf(degrees);
  test::XrTestEnvironment environment(script(g));
  VrMode vr(window_);
  Recording seen(window_, vr);
  const double radius = edit().brushSettings().brush.falloff.radius;
  double bounds[6];  // what VR mode places (the visible props)
  window_.viewport()->renderer()->ComputeVisiblePropBounds(bounds);

  start(vr);
  QSignalSpy ended(&vr.presenter(), &XrPresenter::ended);
  ASSERT_TRUE(ended.wait(60000));
  EXPECT_FALSE(ended.at(0).at(0).toBool());  // the runtime left, not lost
  ASSERT_TRUE(errors_.isEmpty()) << errors_.join("; ").toStdString();

  // The grab previewed live, on the desktop too, and committed on the worker.
  EXPECT_GE(seen.previews, 2);
  EXPECT_EQ(seen.previewsShownOnDesktop, seen.previews);
  EXPECT_GE(seen.hoverShown, 5);  // from the first frame on, the controller at the center
  ASSERT_EQ(seen.jobs, std::vector<EditJobs::Job>{EditJobs::Job::Commit});
  ASSERT_FALSE(seen.committedVertices.empty()) << "no commit";

  // `tvm edit --rigid` on the same folder with the same brush gives the same bits.
  const Eigen::Vector3f t = (g.moved.cast<double>() - g.c.cast<double>()).cast<float>();
  const test::CommandResult r = tvmEditRigid(folder_, scratch_ / "tvm-edit", t, degrees, radius);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Sequence cli = loadSequence(scratch_ / "tvm-edit");
  ASSERT_EQ(cli.frameCount(), static_cast<int>(seen.committedVertices.size()));
  int changed = 0;
  const Sequence opened = loadSequence(folder_);
  for (int f = 0; f < cli.frameCount(); ++f) {
    EXPECT_TRUE(sameBits(seen.committedVertices[f], cli.frames[f].vertices)) << "frame " << f;
    EXPECT_TRUE(sameBits(seen.committedCenters[f], *cli.frames[f].centers)) << "frame " << f;
    changed += !sameBits(seen.committedVertices[f], opened.frames[f].vertices);
  }
  EXPECT_EQ(changed, cli.frameCount());  // carried to every frame
  // The grabbed center went where the controller took it (closed form: c + T).
  EXPECT_LT((seen.committedCenters[0].row(kCenter).transpose() - g.moved).norm(), 1e-6f);

  // The headset showed the progress bar, full once the commit was done; two pulses on the
  // right hand: the grab, and the commit once it was done.
  EXPECT_GE(fullBarFrames(environment, seen), 1);
  EXPECT_EQ(rightHandPulses(environment), 2);

  // A undid it through the window's history (what Ctrl+Z does): the opened frames.
  ASSERT_FALSE(seen.undoneVertices.empty()) << "no undo";
  for (int f = 0; f < opened.frameCount(); ++f)
    EXPECT_TRUE(sameBits(seen.undoneVertices[f], opened.frames[f].vertices)) << "frame " << f;
  EXPECT_TRUE(window_.redoAction()->isEnabled());
  // The stick: one frame on (the timeline follows), the radius × 2^(0.5 · 30 frames · period)
  // (the brush dock follows).
  EXPECT_EQ(window_.model().currentFrame(), 1);
  EXPECT_EQ(window_.timeline()->frame(), 1);
  QTRY_COMPARE(window_.timeline()->slider()->value(), 1);
  const double expected = radius * std::exp2(0.5 * 30 * kPeriod);
  EXPECT_NEAR(edit().brushSettings().brush.falloff.radius, expected, 1e-6 * expected);
  EXPECT_NEAR(window_.findChild<BrushPanel*>("brushPanel")
                  ->findChild<QDoubleSpinBox*>("brushRadius")
                  ->value(),
              expected, 1e-4);
  // The click recentred the scene: 2 units tall, so metres; the middle of its bottom on the
  // floor 1.2 m in front of the head, unturned (the head looks along −z).
  const Similarity placed = vr.presenter().sceneToRoom();
  EXPECT_DOUBLE_EQ(placed.scale, 1);
  const Eigen::Vector3d bottom(0.5 * (bounds[0] + bounds[1]), bounds[2],
                               0.5 * (bounds[4] + bounds[5]));
  EXPECT_LT((placed.apply(bottom) - Eigen::Vector3d(0, 0, 2 - 1.2)).norm(), 1e-9)
      << placed.apply(bottom).transpose();
  EXPECT_EQ(environment.validationReport(), "");
}

TEST_F(VrModeTest, ALostSessionMidGrabCancelsTheStroke) {
  Grab g;
  g.c = window_.model().frame()->centers->row(kCenter).transpose();
  g.moved = g.c + Eigen::Vector3f(0.3f, 0, 0);
  g.turn = Eigen::Quaternionf::Identity();
  g.lose = 15;
  test::XrTestEnvironment environment(script(g));
  VrMode vr(window_);
  int previews = 0;
  QObject context;  // the connection ends with the test
  QObject::connect(&edit().input(), &EditInput::previewChanged, &context, [&] { ++previews; });
  start(vr);
  QSignalSpy ended(&vr.presenter(), &XrPresenter::ended);
  ASSERT_TRUE(ended.wait(60000));
  EXPECT_TRUE(ended.at(0).at(0).toBool());  // lost
  EXPECT_GE(previews, 1);                   // it was grabbing
  EXPECT_FALSE(edit().input().isDragging());
  EXPECT_FALSE(edit().isBusy());
  EXPECT_FALSE(edit().document()->hasEdits());
  EXPECT_FALSE(vr.action()->isChecked());
  const Sequence opened = loadSequence(folder_);
  for (int f = 0; f < opened.frameCount(); ++f) {
    EXPECT_TRUE(sameBits(edit().session()->vertices(f), opened.frames[f].vertices));
    EXPECT_TRUE(sameBits(window_.model().sequence()->frames[f].vertices,
                         opened.frames[f].vertices));  // the desktop dropped the preview
  }
}

}  // namespace
}  // namespace tvm
