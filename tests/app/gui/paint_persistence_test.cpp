// The paint mask outlives the window: after a crash the recovered session has it, a clean
// close and reopen of the folder brings it back, and so does opening the saved folder; the
// saved edits.json still holds each stroke's own mask and replays bit for bit.
#include <gtest/gtest.h>

#include <QFile>
#include <QSignalSpy>
#include <memory>

#include "app/gui/edit_autosave.h"
#include "app/gui/edit_controller.h"
#include "app/gui/paint_fixture.h"
#include "pipeline/edit/edit_log.h"

namespace tvm {
namespace {

using test::qpath;
using test::sameBits;

class PaintPersistenceTest : public test::PaintFixture {
 protected:
  static std::unique_ptr<MainWindow> quietWindow() {
    auto window = std::make_unique<MainWindow>();
    window->setErrorReporter([](const QString&, const QString&) {});
    window->setUnsavedChangesHook([] { return MainWindow::UnsavedAnswer::Discard; });
    return window;
  }
  static void expectMask(MainWindow& window, const std::vector<float>& paint,
                         const std::vector<int32_t>& locked) {
    const Brush& brush = window.editController().brushSettings().brush;
    EXPECT_TRUE(sameBits(brush.paint, paint));
    EXPECT_EQ(brush.locked, locked);
  }
};

TEST_F(PaintPersistenceTest, TheMaskComesBackAfterACrashAReopenAndInTheSavedFolder) {
  openSpheres();
  const int k = frontCenter();
  const int m = pickableNeighbour(k);
  ASSERT_GE(m, 0);
  // Weights 0.3 around k, then a move of m that uses them.
  pressToolKey(Qt::Key_P);
  panel().setMode(PaintMode::Weight);
  panel().findChild<QDoubleSpinBox*>("paintValue")->setValue(0.3);
  panel().findChild<QDoubleSpinBox*>("paintRadius")->setValue(0.6);
  click(k);
  const std::vector<float> weights = weightsAround(k, 0.6, 0.3f);
  ASSERT_TRUE(sameBits(edit().brushSettings().brush.paint, weights));
  pressToolKey(Qt::Key_W);
  QSignalSpy committed(&edit(), &EditController::committed);
  drag(screenPosition(m), screenPosition(m) + QPointF(30, 20));
  ASSERT_TRUE(committed.wait(20000)) << errors_.join("; ").toStdString();
  // Then a lock no edit has used: only the mask file knows it.
  pressToolKey(Qt::Key_P);
  panel().setMode(PaintMode::Lock);
  panel().findChild<QDoubleSpinBox*>("paintRadius")->setValue(0.0);
  click(k);
  const std::vector<int32_t> locked{k};
  expectMask(window_, weights, locked);
  EXPECT_TRUE(QFile::exists(maskPath(qpath(folder_))));
  std::vector<Points> edited = currentVertices();

  // A crash (this window never closes): the next one recovers the edit and has the mask.
  {
    std::unique_ptr<MainWindow> next = quietWindow();
    int asked = 0;
    next->findChild<EditAutosave*>("autosave")->setRecoveryHook([&](const QString&, int) {
      return ++asked, true;
    });
    QSignalSpy recovered(&next->editController(), &EditController::recovered);
    openIn(*next, folder_);
    ASSERT_TRUE(recovered.wait(20000));
    EXPECT_EQ(asked, 1);
    expectMask(*next, weights, locked);
    for (int f = 0; f < next->editController().session()->frameCount(); ++f)
      EXPECT_TRUE(sameBits(next->editController().session()->vertices(f), edited[f]));
    next->editController().jobs().wait();
  }

  // The save: edits.json holds the stroke's own mask (the weights, not the later lock) and
  // replays on the input to the same vertices, bit for bit.
  const std::filesystem::path saved = scratch_ / "saved";
  QSignalSpy savedSpy(&edit(), &EditController::saved);
  ASSERT_TRUE(window_.saveAs(saved));
  ASSERT_TRUE(savedSpy.wait(20000)) << errors_.join("; ").toStdString();
  const EditLog log = readEditLog(saved / "edits.json");
  ASSERT_EQ(log.strokes.size(), 1u);
  EXPECT_TRUE(sameBits(log.strokes[0].brush.paint, weights));
  EXPECT_TRUE(log.strokes[0].brush.locked.empty());
  EditDocument replayed(std::make_unique<EditSession>(Sequence(sequence_), log.settings));
  replayed.replay(log);
  for (int f = 0; f < replayed.session().frameCount(); ++f)
    EXPECT_TRUE(sameBits(replayed.session().vertices(f), edited[f])) << "frame " << f;

  // A clean close and a reopen: nothing to recover, the mask is back all the same.
  ASSERT_TRUE(window_.close());
  {
    std::unique_ptr<MainWindow> next = quietWindow();
    int asked = 0;
    next->findChild<EditAutosave*>("autosave")->setRecoveryHook([&](const QString&, int) {
      return ++asked, false;
    });
    openIn(*next, folder_);
    QTest::qWait(50);
    EXPECT_EQ(asked, 0);
    EXPECT_EQ(next->editController().history().applied, 0);
    expectMask(*next, weights, locked);
    EXPECT_FALSE(next->editController().canUndo()) << "a restored mask is no undo step";
    // The saved folder has it too, and its History shows the stroke that made it (which
    // cannot be undone: the folder holds its result).
    openIn(*next, saved);
    expectMask(*next, weights, locked);
    ASSERT_EQ(next->editController().history().texts.size(), 1);
    EXPECT_TRUE(next->editController().history().texts[0].endsWith(
        QStringLiteral("(saved in the opened folder)")));
    EXPECT_EQ(next->editController().history().fixed, 1);
    EXPECT_FALSE(next->editController().canUndo());
    EXPECT_FALSE(next->editController().isDirty());
    next->close();
  }
  removeMask(qpath(saved));
  removeAutosave(qpath(saved));
}

TEST_F(PaintPersistenceTest, AMaskOfOtherCentersOrADamagedFileIsIgnored) {
  openSpheres();
  const QString folder = qpath(folder_);
  // The right size, then one center too many, then torn JSON.
  writeMask(folder, {std::vector<float>(60, 0.5f), {3, 7}});
  ASSERT_TRUE(readMask(folder, 60).has_value());
  EXPECT_TRUE(sameBits(readMask(folder, 60)->weights, std::vector<float>(60, 0.5f)));
  EXPECT_FALSE(readMask(folder, 59).has_value());
  writeMask(folder, {{}, {3, 60}});
  EXPECT_FALSE(readMask(folder, 60).has_value());
  QFile file(maskPath(folder));
  ASSERT_TRUE(file.open(QIODevice::WriteOnly));
  file.write("{\"input_folder\": ");
  file.close();
  EXPECT_FALSE(readMask(folder, 60).has_value());
  // An empty mask leaves no file.
  writeMask(folder, {});
  EXPECT_FALSE(QFile::exists(maskPath(folder)));
}

}  // namespace
}  // namespace tvm
