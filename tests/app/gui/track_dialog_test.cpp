// Sequence > Track… in a real window: an untracked sequence opens for viewing and points to
// the action; the dialog tracks on a worker into a new folder beside the input, which the
// window then opens for editing; it writes the files `tvm track` writes, a cancel before the
// first frame writes nothing and leaves the window as it was, a later one keeps the finished
// frames as `tvm track` does and Resume completes them; --refine is offered and an
// interrupted `tvm track` run resumes; the elastic term's weight and tolerance set in the
// dialog are the ones the run records.
#include <gtest/gtest.h>

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QTest>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/gui/editing_fixture.h"
#include "app/gui/track_dialog.h"
#include "pipeline/formats/sequence_loader.h"
#include "pipeline/model/error.h"
#include "pipeline/runs/tracking_run.h"
#include "support/run_command.h"
#include "widgets/sample_sequence.h"

namespace tvm {
namespace {

using test::qpath;
namespace fs = std::filesystem;

// Every file under `folder` by its path relative to it, with its bytes; tracking.json without
// its timings (the one thing two runs of the same tracking write differently).
std::map<std::string, std::string> filesUnder(const fs::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (entry.path().filename() == "tracking.json") {
      nlohmann::json report = nlohmann::json::parse(bytes);
      report.erase("seconds");
      bytes = report.dump(2);
    }
    files[fs::relative(entry.path(), folder).generic_string()] = std::move(bytes);
  }
  return files;
}

// The names of the two maps' files that differ (or are in one only).
std::vector<std::string> differences(const std::map<std::string, std::string>& a,
                                     const std::map<std::string, std::string>& b) {
  std::vector<std::string> names;
  for (const auto& [name, bytes] : a)
    if (!b.count(name) || b.at(name) != bytes) names.push_back(name);
  for (const auto& [name, bytes] : b)
    if (!a.count(name)) names.push_back(name);
  return names;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names)
    text += n + " ";
  return text;
}

class TrackDialogTest : public test::EditingFixture {
 protected:
  // Opens an untracked sphere sequence (viewing only).
  void openUntracked() {
    test::SphereSequenceOptions options;
    options.centers = 0;
    options.frames = 3;
    folder_ = scratch_ / "untracked";
    test::writeSequenceFolder(test::makeSphereSequence(options), folder_);
    QSignalSpy loaded(&window_, &MainWindow::sequenceLoaded);
    ASSERT_TRUE(window_.openFolder(qpath(folder_)));
    ASSERT_TRUE(loaded.wait(20000));
    edit().jobs().waitUntilPrepared();
    ASSERT_FALSE(edit().hasSession());
  }

  // Tracks into `target` on the dialog's worker and waits until the window has opened it.
  void trackAndOpen(TrackDialog* dialog, const std::filesystem::path& target) {
    dialog->setOutputFolder(qpath(target));
    QSignalSpy tracked(dialog, &TrackDialog::tracked);
    QSignalSpy loaded(&window_, &MainWindow::sequenceLoaded);
    ASSERT_TRUE(dialog->start());
    ASSERT_TRUE(tracked.wait(60000)) << errors_.join("; ").toStdString();
    ASSERT_TRUE(loaded.count() > 0 || loaded.wait(20000));
    edit().jobs().waitUntilPrepared();
    folder_ = target;  // its autosave goes with the fixture
  }

  // A small run by parity (the spheres are closed) whose frames run up to `maxIterations`,
  // none stopping early (convergence 0).
  static void setUnconvergedRun(TrackDialog* dialog, int maxIterations) {
    TrackingSettings settings = dialog->settings();
    settings.sampling.centers = 10;
    settings.voxelizer.resolution = 24;
    settings.voxelizer.insideTest = InsideTest::Parity;
    settings.maxIterations = maxIterations;
    settings.convergence = 0;
    dialog->setSettings(settings);
  }

  TrackDialog* openDialog() {
    EXPECT_TRUE(window_.findChild<QAction*>("track")->isEnabled());
    window_.findChild<QAction*>("track")->trigger();
    auto* dialog = window_.findChild<TrackDialog*>();
    EXPECT_NE(dialog, nullptr);
    return dialog;
  }
};

TEST_F(TrackDialogTest, TrackingOpensTheTrackedCopyForEditing) {
  openUntracked();
  EXPECT_TRUE(window_.statusBar()->currentMessage().contains("Sequence > Track"))
      << window_.statusBar()->currentMessage().toStdString();
  TrackDialog* dialog = openDialog();
  ASSERT_NE(dialog, nullptr);
  // Beside the input, never the input.
  const std::filesystem::path suggested = dialog->outputFolder().toStdString();
  EXPECT_EQ(suggested.parent_path(), folder_.parent_path());
  EXPECT_NE(suggested, folder_);
  dialog->findChild<QSpinBox*>("centers")->setValue(10);
  dialog->findChild<QSpinBox*>("grid")->setValue(24);
  dialog->findChild<QComboBox*>("inside")->setCurrentIndex(1);  // parity: the spheres are closed
  const std::filesystem::path target = scratch_ / "tracked";
  dialog->setOutputFolder(qpath(target));

  QSignalSpy tracked(dialog, &TrackDialog::tracked);
  QSignalSpy loaded(&window_, &MainWindow::sequenceLoaded);
  ASSERT_TRUE(dialog->start());
  EXPECT_TRUE(dialog->isRunning());
  EXPECT_TRUE(dialog->findChild<QProgressBar*>("progress")->isVisibleTo(dialog));
  ASSERT_TRUE(tracked.wait(60000)) << errors_.join("; ").toStdString();
  ASSERT_TRUE(loaded.count() > 0 || loaded.wait(20000));
  edit().jobs().waitUntilPrepared();

  EXPECT_EQ(window_.model().folder(), qpath(target));
  ASSERT_TRUE(edit().hasSession());
  EXPECT_EQ(edit().session()->centerCount(), 10);
  EXPECT_TRUE(std::filesystem::exists(target / "tracking.json"));
  // The input is untouched: still no centers there.
  EXPECT_FALSE(loadSequence(folder_).hasCenters());
  // Every tracked center is inside the sphere of its frame (radius 1, moving 0.4 per frame).
  const Sequence& shown = *window_.model().sequence();
  for (int f = 0; f < shown.frameCount(); ++f) {
    const Eigen::Vector3f middle(0.4f * f, 0.0f, 0.0f);
    for (int k = 0; k < shown.frames[f].centers->rows(); ++k)
      EXPECT_LT((shown.frames[f].centers->row(k).transpose() - middle).norm(), 1.0f)
          << "frame " << f << " center " << k;
  }

  // Editing works: drag the front center.
  window_.model().setMeshOpacity(0.3);
  viewport().grabViewport();
  const int k = frontCenter();
  const QPointF at = screenPosition(k);
  const Points tracked0 = *shown.frames[0].centers;
  QSignalSpy committed(&edit(), &EditController::committed);
  drag(at, at + QPointF(40, -20), 4);
  ASSERT_TRUE(committed.wait(20000)) << errors_.join("; ").toStdString();
  EXPECT_GT((edit().session()->center(0, k) - tracked0.row(k).transpose()).norm(), 0.01f);
  window_.grab().save(qpath(test::testOutput() / "track-dialog-tracked.png"));
  folder_ = target;  // its autosave goes with the fixture
}

// A cancel before the first frame is done: nothing to resume, so nothing is left.
TEST_F(TrackDialogTest, ACancelledTrackingWritesNothingAndChangesNothing) {
  openUntracked();
  TrackDialog* dialog = openDialog();
  ASSERT_NE(dialog, nullptr);
  // Enough work that the cancel lands while it runs.
  dialog->findChild<QSpinBox*>("centers")->setValue(200);
  dialog->findChild<QSpinBox*>("grid")->setValue(96);
  const std::filesystem::path target = scratch_ / "never";
  dialog->setOutputFolder(qpath(target));
  QSignalSpy cancelled(dialog, &TrackDialog::cancelled);
  QSignalSpy tracked(dialog, &TrackDialog::tracked);
  ASSERT_TRUE(dialog->start());
  dialog->cancel();
  dialog->waitForJob();
  ASSERT_EQ(cancelled.count(), 1);
  EXPECT_EQ(tracked.count(), 0);
  EXPECT_FALSE(dialog->isRunning());
  EXPECT_FALSE(std::filesystem::exists(target));
  EXPECT_EQ(window_.model().folder(), qpath(folder_));
  EXPECT_FALSE(edit().hasSession());
  // Nothing beside the input either (no half-written temporary folder).
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(scratch_.path()))
    ++entries;
  EXPECT_EQ(entries, 1);
  // The dialog stays open for another try.
  EXPECT_TRUE(dialog->isVisible());
  EXPECT_TRUE(dialog->findChild<QPushButton*>("track")->isEnabled());
}

// The rest-shape weight λ and tolerance τ start at the tracker's published defaults (3 and
// 0.75 voxel) and what the user types reaches the run: its tracking.json records them.
TEST_F(TrackDialogTest, TheElasticTermsWeightAndToleranceReachTheRun) {
  openUntracked();
  TrackDialog* dialog = openDialog();
  ASSERT_NE(dialog, nullptr);
  EXPECT_DOUBLE_EQ(dialog->findChild<QDoubleSpinBox*>("restWeight")->value(), 3.0);
  EXPECT_DOUBLE_EQ(dialog->findChild<QDoubleSpinBox*>("restTolerance")->value(), 0.75);
  EXPECT_TRUE(dialog->findChild<QDoubleSpinBox*>("restWeight")->toolTip().contains("Default 3"));
  EXPECT_TRUE(
      dialog->findChild<QDoubleSpinBox*>("restTolerance")->toolTip().contains("Default 0.75"));
  // Typed, as a user enters them (no Enter: in the dialog it presses Track).
  auto type = [](QDoubleSpinBox* box, const QString& text) {
    box->selectAll();
    QTest::keyClicks(box, text);
  };
  type(dialog->findChild<QDoubleSpinBox*>("restWeight"), QStringLiteral("1.25"));
  type(dialog->findChild<QDoubleSpinBox*>("restTolerance"), QStringLiteral("0.4"));
  EXPECT_DOUBLE_EQ(dialog->settings().restShapeWeight, 1.25);
  EXPECT_DOUBLE_EQ(dialog->settings().restShapeTolerance, 0.4);

  dialog->findChild<QSpinBox*>("centers")->setValue(10);
  dialog->findChild<QSpinBox*>("grid")->setValue(24);
  dialog->findChild<QComboBox*>("inside")->setCurrentIndex(1);  // parity: the spheres are closed
  const std::filesystem::path target = scratch_ / "elastic";
  ASSERT_NO_FATAL_FAILURE(trackAndOpen(dialog, target));
  std::ifstream file(target / "tracking.json");
  ASSERT_TRUE(file.good());
  const nlohmann::json report = nlohmann::json::parse(file);
  EXPECT_DOUBLE_EQ(report.at("settings").at("tracking").at("rest_shape_weight").get<double>(),
                   1.25);
  EXPECT_DOUBLE_EQ(report.at("settings").at("tracking").at("rest_shape_tolerance").get<double>(),
                   0.4);
}

// A job whose frames stop at the iteration cap (convergence 0 never stops early) says so
// when it finishes: a non-modal notice naming the frames, and the same words in the status
// bar after the tracked folder has loaded.
TEST_F(TrackDialogTest, FramesStoppedAtTheIterationCapAreNamedAfterTheJob) {
  openUntracked();
  TrackDialog* dialog = openDialog();
  ASSERT_NE(dialog, nullptr);
  setUnconvergedRun(dialog, 2);
  ASSERT_NO_FATAL_FAILURE(trackAndOpen(dialog, scratch_ / "capped"));

  auto* notice = window_.findChild<QMessageBox*>(QStringLiteral("trackingNotice"));
  ASSERT_NE(notice, nullptr);
  EXPECT_TRUE(notice->isVisible());
  EXPECT_FALSE(notice->isModal());
  EXPECT_TRUE(notice->text().contains(QStringLiteral("2 of 2 tracked frames (1–2)")))
      << notice->text().toStdString();
  EXPECT_TRUE(notice->text().contains(QStringLiteral("2 per frame, 200 for frame 1")));
  const QString status = window_.statusBar()->currentMessage();
  EXPECT_TRUE(status.contains(QStringLiteral("Loaded 3 frame"))) << status.toStdString();
  EXPECT_TRUE(status.contains(QStringLiteral("(1–2)"))) << status.toStdString();
  notice->close();
}

// The Refine box asks for `--refine`; an output folder holding an interrupted `tvm track`
// run offers Resume, which finishes it with the run's own settings: the centers are bit for
// bit those of an uninterrupted run, and the window opens the finished folder.
TEST_F(TrackDialogTest, RefineIsOfferedAndAnInterruptedRunResumes) {
  openUntracked();
  TrackDialog* dialog = openDialog();
  ASSERT_NE(dialog, nullptr);
  EXPECT_FALSE(dialog->settings().refinement.has_value());
  dialog->findChild<QCheckBox*>("refine")->setChecked(true);
  EXPECT_TRUE(dialog->settings().refinement.has_value());
  dialog->findChild<QCheckBox*>("refine")->setChecked(false);

  TrackingSettings settings;
  settings.sampling.centers = 10;
  settings.voxelizer.resolution = 24;
  settings.voxelizer.insideTest = InsideTest::Parity;
  const Sequence& input = *window_.model().sequence();
  const std::filesystem::path whole = scratch_ / "whole", partial = scratch_ / "partial";
  startTrackingRun(input, settings, CentersFormat::Bin, whole, folder_);
  // Interrupted as soon as its first frame is on disk.
  std::atomic<bool> stop = false;
  EXPECT_THROW(startTrackingRun(input, settings, CentersFormat::Bin, partial, folder_,
                                [&](double, std::string_view) {
                                  if (!stop) {
                                    try {
                                      stop = readInterruptedRun(partial).framesDone >= 1;
                                    } catch (const Error&) {
                                    }
                                  }
                                  return !stop;
                                }),
               Cancelled);
  const InterruptedRun left = readInterruptedRun(partial);
  ASSERT_GE(left.framesDone, 1u);
  ASSERT_LT(left.framesDone, left.frameCount);

  EXPECT_FALSE(dialog->canResume());
  dialog->setOutputFolder(qpath(partial));
  ASSERT_TRUE(dialog->canResume());
  EXPECT_TRUE(dialog->findChild<QPushButton*>("resume")->isVisibleTo(dialog));
  QSignalSpy tracked(dialog, &TrackDialog::tracked);
  QSignalSpy loaded(&window_, &MainWindow::sequenceLoaded);
  QTest::mouseClick(dialog->findChild<QPushButton*>("resume"), Qt::LeftButton);
  ASSERT_TRUE(tracked.wait(60000)) << errors_.join("; ").toStdString();
  ASSERT_TRUE(loaded.count() > 0 || loaded.wait(20000));
  edit().jobs().waitUntilPrepared();
  EXPECT_EQ(window_.model().folder(), qpath(partial));
  const Sequence resumed = loadSequence(partial), reference = loadSequence(whole);
  ASSERT_TRUE(resumed.hasCenters());
  ASSERT_EQ(resumed.frameCount(), reference.frameCount());
  for (int f = 0; f < resumed.frameCount(); ++f)
    EXPECT_TRUE(test::sameBits(*resumed.frames[f].centers, *reference.frames[f].centers))
        << "frame " << f;
  folder_ = partial;  // its autosave goes with the fixture
}

// The dialog makes the run `tvm track` makes: the same files, byte for byte (tracking.json
// but for its timings), in the same layout.
TEST_F(TrackDialogTest, TheDialogWritesTheFilesTvmTrackWrites) {
  openUntracked();
  const fs::path input = folder_;
  TrackDialog* dialog = openDialog();
  ASSERT_NE(dialog, nullptr);
  dialog->findChild<QSpinBox*>("centers")->setValue(10);
  dialog->findChild<QSpinBox*>("grid")->setValue(24);
  dialog->findChild<QComboBox*>("inside")->setCurrentIndex(1);  // parity: the spheres are closed
  const fs::path gui = scratch_ / "gui", cli = scratch_ / "cli";
  ASSERT_NO_FATAL_FAILURE(trackAndOpen(dialog, gui));
  const test::CommandResult result =
      test::runCommand({TVM_CLI, "track", input.string(), "--centers", "10", "--grid", "24",
                        "--inside", "parity", "--out", cli.string(), "--quiet"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto written = filesUnder(gui), expected = filesUnder(cli);
  EXPECT_TRUE(written.count("tracking.json"));
  EXPECT_TRUE(written.count("centers/mesh_0002.bin"));
  EXPECT_TRUE(written.count("centers/transform_10_0002.txt"));
  EXPECT_FALSE(written.count("tracking_state.bin"));
  EXPECT_EQ(written.size(), expected.size());
  EXPECT_TRUE(differences(written, expected).empty()) << joined(differences(written, expected));
}

// Cancelled after its first frames, a run keeps them as `tvm track` keeps them on Ctrl-C (the
// same files, the state to resume from, tracking.json incomplete); the dialog offers Resume,
// which completes the folder into what an uninterrupted `tvm track` run writes.
TEST_F(TrackDialogTest, ACancelledRunKeepsItsFramesAndResumeCompletesThem) {
  openUntracked();
  const fs::path input = folder_;
  TrackDialog* dialog = openDialog();
  ASSERT_NE(dialog, nullptr);
  // Frame 2 runs every one of its iterations (frame 1 has its own cap of 200): long enough
  // that the cancel lands in it.
  setUnconvergedRun(dialog, 20000);
  const fs::path part = scratch_ / "part", cli = scratch_ / "cli";
  dialog->setOutputFolder(qpath(part));
  QSignalSpy cancelled(dialog, &TrackDialog::cancelled);
  ASSERT_TRUE(dialog->start());
  size_t done = 0;
  while (dialog->isRunning() && done < 2) {
    QTest::qWait(5);
    try {
      done = readInterruptedRun(part).framesDone;
    } catch (const Error&) {
    }
  }
  dialog->cancel();
  dialog->waitForJob();
  ASSERT_EQ(cancelled.count(), 1) << "the run finished before the cancel";
  const InterruptedRun left = readInterruptedRun(part);
  EXPECT_GE(left.framesDone, 2u);
  EXPECT_LT(left.framesDone, 3u);
  EXPECT_TRUE(dialog->canResume());
  EXPECT_TRUE(dialog->findChild<QPushButton*>("resume")->isVisibleTo(dialog));
  EXPECT_FALSE(window_.model().folder() == qpath(part));  // nothing opened

  const test::CommandResult result = test::runCommand(
      {TVM_CLI, "track", input.string(), "--centers", "10", "--grid", "24", "--inside", "parity",
       "--convergence", "0", "--max-iterations", "20000", "--out", cli.string(), "--quiet"});
  ASSERT_EQ(result.exitCode, 0) << result.err;
  // The finished frames are the uninterrupted run's; the state and report are there.
  const auto kept = filesUnder(part), whole = filesUnder(cli);
  EXPECT_TRUE(kept.count("tracking_state.bin"));
  for (const char* name :
       {"centers/mesh_0000.bin", "centers/mesh_0001.bin", "centers/transform_10_0000.txt",
        "centers/transform_10_0001.txt", "meshes/mesh_0000.obj", "meshes/mesh_0002.obj"}) {
    ASSERT_TRUE(kept.count(name)) << name;
    EXPECT_EQ(kept.at(name), whole.at(name)) << name;
  }
  EXPECT_FALSE(kept.count("centers/mesh_0002.bin"));

  QSignalSpy tracked(dialog, &TrackDialog::tracked);
  QSignalSpy loaded(&window_, &MainWindow::sequenceLoaded);
  QTest::mouseClick(dialog->findChild<QPushButton*>("resume"), Qt::LeftButton);
  ASSERT_TRUE(tracked.wait(120000)) << errors_.join("; ").toStdString();
  ASSERT_TRUE(loaded.count() > 0 || loaded.wait(20000));
  edit().jobs().waitUntilPrepared();
  folder_ = part;  // its autosave goes with the fixture
  const auto resumed = filesUnder(part);
  EXPECT_EQ(resumed.size(), whole.size());
  EXPECT_TRUE(differences(resumed, whole).empty()) << joined(differences(resumed, whole));
}

}  // namespace
}  // namespace tvm
