// The Inspect workspace on the project's own sample (`tvm synth`: a walking humanoid with its
// skeleton): the skeleton gives the ground-truth metric, the colour bar and the outliers show,
// and the window is saved as test-output/inspect-workspace.png (the README's picture).
#include <gtest/gtest.h>

#include <QAction>
#include <QImage>
#include <QLineEdit>
#include <QPixmap>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>
#include <filesystem>
#include <fstream>

#include "app/gui/inspect/inspect_scene.h"
#include "app/gui/inspect/inspect_workspace.h"
#include "app/gui/main_window.h"
#include "support/test_paths.h"
#include "synth/humanoid_generator.h"
#include "widgets/metric_color_bar.h"

namespace tvm {
namespace {

TEST(InspectSample, MeasuresTheGroundTruthErrorOfAGeneratedSampleAndShowsItsWorstCenter) {
  test::ScratchDir scratch;
  synth::SynthOptions options;
  options.frames = 24;
  options.vertices = 4000;
  options.centers = 300;
  const std::filesystem::path folder = scratch / "walk";
  synth::writeSample(synth::synthesize(options), folder, false);
  std::ofstream(folder / "tracking.json")
      << R"({"settings": {"voxelization": {"grid": 96, "inside_test": "auto",)"
      << R"( "sequence_voxel_size": true, "winding_beta": 2.0}}})";

  MainWindow window;
  QStringList errors;
  window.setErrorReporter([&](const QString&, const QString& m) { errors << m; });
  window.resize(1280, 820);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_TRUE(window.openFolder(QString::fromStdString(folder.string())));
  ASSERT_TRUE(window.waitUntilReady()) << errors.join("; ").toStdString();
  auto* inspect = window.findChild<InspectWorkspace*>(QStringLiteral("inspectWorkspace"));
  QSignalSpy measured(inspect, &InspectWorkspace::measured);
  window.findChild<QAction*>(QStringLiteral("inspectMode"))->trigger();
  ASSERT_TRUE(measured.wait(120000)) << errors.join("; ").toStdString();
  ASSERT_TRUE(inspect->measurement()->table.has(CenterMetric::GroundTruthError));

  inspect->setMetric(CenterMetric::KabschRmsd);
  EXPECT_TRUE(inspect->scene().colorBar().isVisible());
  auto* table = window.findChild<QTableView*>(QStringLiteral("outliersTable"));
  ASSERT_GT(table->model()->rowCount(), 0);
  table->setCurrentIndex(table->model()->index(0, 0));
  EXPECT_GE(inspect->selectedCenter(), 0);
  window.findChild<QLineEdit*>(QStringLiteral("noteComment"))
      ->setText(QStringLiteral("left forearm: the neighbourhood twists"));
  QTest::mouseClick(window.findChild<QPushButton*>(QStringLiteral("addNote")), Qt::LeftButton);
  EXPECT_EQ(inspect->review().notes.size(), 1u);

  QTest::qWait(100);  // the docks and the plots lay out
  const std::filesystem::path output = std::filesystem::path(TVM_BINARY_DIR) / "test-output";
  std::filesystem::create_directories(output);
  // Small enough for the README (docs/inspect-workspace.png is this file): 1000 pixels wide,
  // an indexed palette.
  window.grab()
      .toImage()
      .scaledToWidth(1000, Qt::SmoothTransformation)
      .convertToFormat(QImage::Format_Indexed8)
      .save(QString::fromStdString((output / "inspect-workspace.png").string()));
  window.close();
}

}  // namespace
}  // namespace tvm
