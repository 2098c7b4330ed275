// The Paint dock's mode, value and radius come back on the next start (QSettings); the
// radius is kept in mean center spacings, so it scales with the sequence.
#include <gtest/gtest.h>

#include <QComboBox>

#include "app/gui/main_window.h"
#include "widgets/paint_fixture.h"
#include "widgets/sample_sequence.h"

namespace tvm {
namespace {

using PaintSettingsTest = test::PaintFixture;

TEST_F(PaintSettingsTest, TheDocksChoicesComeBackOnTheNextStart) {
  openSpheres();
  panel().modeBox()->setCurrentIndex(1);  // Lock, as a user picks it
  panel().valueBox()->setValue(0.35);
  panel().radiusBox()->setValue(0.45);

  MainWindow next;  // the next start
  next.setErrorReporter([this](const QString&, const QString& message) { errors_ << message; });
  EXPECT_EQ(next.maskPanel()->mode(), PaintMode::Lock);
  EXPECT_DOUBLE_EQ(next.maskPanel()->value(), 0.35);
  openIn(next, folder_);
  EXPECT_NEAR(next.maskPanel()->radius(), 0.45, 1e-4);
  // The same sequence twice as large: twice the radius.
  Sequence twice = sequence_;
  for (Frame& frame : twice.frames) {
    frame.vertices *= 2.0f;
    *frame.centers *= 2.0f;
  }
  const std::filesystem::path folder = scratch_ / "twice";
  test::writeSequenceFolder(twice, folder);
  openIn(next, folder);
  EXPECT_NEAR(next.maskPanel()->radius(), 0.9, 1e-4);
  EXPECT_TRUE(errors_.isEmpty()) << errors_.join("; ").toStdString();
}

}  // namespace
}  // namespace tvm
