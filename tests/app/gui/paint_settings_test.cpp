// The Paint dock's mode, value and radius come back on the next start (QSettings); the
// radius is kept in mean center spacings, so it scales with the sequence. So does the View
// menu's "Colour centers by" choice.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QMenu>

#include "app/gui/main_window.h"
#include "app/gui/paint_fixture.h"
#include "widgets/sample_sequence.h"

namespace tvm {
namespace {

using PaintSettingsTest = test::PaintFixture;

TEST_F(PaintSettingsTest, TheDocksChoicesComeBackOnTheNextStart) {
  openSpheres();
  panel().findChild<QComboBox*>("paintMode")->setCurrentIndex(1);  // Lock, as a user picks it
  panel().findChild<QDoubleSpinBox*>("paintValue")->setValue(0.35);
  panel().findChild<QDoubleSpinBox*>("paintRadius")->setValue(0.45);

  MainWindow next;  // the next start
  next.setErrorReporter([this](const QString&, const QString& message) { errors_ << message; });
  EXPECT_EQ(next.findChild<MaskPanel*>("maskPanel")->mode(), PaintMode::Lock);
  EXPECT_DOUBLE_EQ(next.findChild<MaskPanel*>("maskPanel")->value(), 0.35);
  openIn(next, folder_);
  EXPECT_NEAR(next.findChild<MaskPanel*>("maskPanel")->radius(), 0.45, 1e-4);
  // The same sequence twice as large: twice the radius.
  Sequence twice = sequence_;
  for (Frame& frame : twice.frames) {
    frame.vertices *= 2.0f;
    *frame.centers *= 2.0f;
  }
  const std::filesystem::path folder = scratch_ / "twice";
  test::writeSequenceFolder(twice, folder);
  openIn(next, folder);
  EXPECT_NEAR(next.findChild<MaskPanel*>("maskPanel")->radius(), 0.9, 1e-4);
  EXPECT_TRUE(errors_.isEmpty()) << errors_.join("; ").toStdString();
}

// The View > Colour centers by submenu of `window`.
QMenu* colourByMenu(const MainWindow& window) {
  for (QMenu* menu : window.findChildren<QMenu*>())
    if (menu->title() == QStringLiteral("&Colour centers by")) return menu;
  return nullptr;
}

TEST_F(PaintSettingsTest, TheColourCentersByChoiceComesBackOnTheNextStart) {
  openSpheres();
  QMenu* menu = colourByMenu(window_);
  ASSERT_NE(menu, nullptr);
  ASSERT_EQ(menu->actions().size(), 3);
  EXPECT_TRUE(menu->actions()[0]->isChecked());  // falloff, the default
  menu->actions()[2]->trigger();                 // Lock mask, as a user picks it
  EXPECT_EQ(window_.centersPresenter().activeQuantity(), "locks");

  MainWindow next;  // the next start
  next.setErrorReporter([this](const QString&, const QString& message) { errors_ << message; });
  EXPECT_EQ(next.findChild<MaskPanel*>("maskPanel")->coloring(), CenterColoring::LockMask);
  QMenu* nextMenu = colourByMenu(next);
  ASSERT_NE(nextMenu, nullptr);
  ASSERT_EQ(nextMenu->actions().size(), 3);
  EXPECT_FALSE(nextMenu->actions()[0]->isChecked());
  EXPECT_TRUE(nextMenu->actions()[2]->isChecked());
  // The overlay shows the lock mask as soon as a sequence is open.
  openIn(next, folder_);
  EXPECT_EQ(next.centersPresenter().activeQuantity(), "locks");

  // Painted weights, picked in the dock this time, come back too.
  next.findChild<MaskPanel*>("maskPanel")->findChild<QComboBox*>("coloring")->setCurrentIndex(1);
  MainWindow third;
  EXPECT_EQ(third.findChild<MaskPanel*>("maskPanel")->coloring(), CenterColoring::PaintedWeights);
  EXPECT_TRUE(colourByMenu(third)->actions()[1]->isChecked());
  EXPECT_TRUE(errors_.isEmpty()) << errors_.join("; ").toStdString();
}

}  // namespace
}  // namespace tvm
