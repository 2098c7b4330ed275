// Autosave and recovery in real windows: edits are written after every commit and undo; a
// window destroyed without closing (a crash) leaves them, and the next open of the folder
// recovers them to the same vertices; Discard, a clean close or a save removes them.
#include <gtest/gtest.h>

#include <QFile>
#include <QSignalSpy>
#include <QTest>
#include <memory>

#include "app/gui/edit_autosave.h"
#include "app/gui/editing_fixture.h"
#include "widgets/sample_sequence.h"

namespace tvm {
namespace {

using test::qpath;
using test::sameBits;

class AutosaveTest : public test::EditingFixture {
 protected:
  Stroke strokeOn(int center, const Eigen::Vector3f& translation) {
    Stroke stroke;
    stroke.operation = TranslateCenter{center, translation};
    stroke.brush = edit().brushSettings().brush;
    return stroke;
  }

  static void commitIn(MainWindow& window, const Stroke& stroke) {
    QSignalSpy committed(&window.editController(), &EditController::committed);
    ASSERT_TRUE(window.editController().commit(stroke));
    ASSERT_TRUE(committed.wait(20000));
  }

  static std::unique_ptr<MainWindow> quietWindow() {
    auto window = std::make_unique<MainWindow>();
    window->setErrorReporter([](const QString&, const QString&) {});
    window->setUnsavedChangesHook([] { return MainWindow::UnsavedAnswer::Discard; });
    return window;
  }
};

TEST_F(AutosaveTest, ACrashedSessionIsRecoveredToTheSameVertices) {
  test::SphereSequenceOptions options;
  options.frames = 5;
  const Sequence sequence = test::makeSphereSequence(options);
  folder_ = scratch_ / "crashing";
  test::writeSequenceFolder(sequence, folder_);
  const QString file = autosavePath(qpath(folder_));
  QFile::remove(file);

  std::vector<Points> before;
  {
    std::unique_ptr<MainWindow> crashing = quietWindow();
    crashing->findChild<EditAutosave*>("autosave")->setRecoveryHook([](const QString&, int) {
      return false;
    });
    openIn(*crashing, folder_);
    EditController& edit = crashing->editController();
    Stroke stroke;
    stroke.brush = edit.brushSettings().brush;
    stroke.operation = TranslateCenter{2, Eigen::Vector3f(0.0f, 0.3f, 0.0f)};
    commitIn(*crashing, stroke);
    EXPECT_TRUE(QFile::exists(file));
    stroke.operation = RotateAbout{Eigen::Vector3f::UnitY(), 0.4f, 5, Eigen::Vector3f::Zero()};
    stroke.frame = 2;
    commitIn(*crashing, stroke);
    stroke.operation = TranslateCenter{7, Eigen::Vector3f(0.2f, 0.0f, 0.0f)};
    commitIn(*crashing, stroke);
    edit.undo();  // the autosave follows the undo: two strokes are what was there
    ASSERT_EQ(edit.history().applied, 2);
    for (int f = 0; f < edit.session()->frameCount(); ++f)
      before.push_back(edit.session()->vertices(f));
    // Destroyed without the close path, as a crash would leave it.
  }
  ASSERT_TRUE(QFile::exists(file)) << file.toStdString();

  int asked = 0;
  window_.findChild<EditAutosave*>("autosave")
      ->setRecoveryHook([&](const QString& folder, int strokes) {
        ++asked;
        EXPECT_EQ(folder, qpath(folder_));
        EXPECT_EQ(strokes, 2);
        return true;
      });
  QSignalSpy recovered(&edit(), &EditController::recovered);
  openIn(window_, folder_);
  ASSERT_TRUE(recovered.wait(20000));
  EXPECT_EQ(asked, 1);
  EXPECT_EQ(recovered.front().front().toInt(), 2);
  EXPECT_EQ(edit().history().applied, 2);  // one undo step per recovered stroke
  EXPECT_TRUE(window_.isWindowModified());
  for (int f = 0; f < edit().session()->frameCount(); ++f) {
    EXPECT_TRUE(sameBits(edit().session()->vertices(f), before[f])) << "frame " << f;
    EXPECT_TRUE(sameBits(window_.model().sequence()->frames[f].vertices, before[f]));
  }
  // A clean exit removes it (the edits were let go when asked).
  EXPECT_TRUE(window_.close());
  EXPECT_FALSE(QFile::exists(file));
}

TEST_F(AutosaveTest, DiscardingOrSavingRemovesTheAutosave) {
  const Sequence sequence = test::makeSphereSequence({});
  open(sequence, "discarded");
  const QString file = autosavePath(qpath(folder_));
  commitIn(window_, strokeOn(1, Eigen::Vector3f(0.1f, 0.0f, 0.0f)));
  ASSERT_TRUE(QFile::exists(file));
  // Undo back to the original: nothing to lose.
  edit().undo();
  EXPECT_FALSE(QFile::exists(file));
  commitIn(window_, strokeOn(1, Eigen::Vector3f(0.1f, 0.0f, 0.0f)));
  ASSERT_TRUE(QFile::exists(file));
  QSignalSpy saved(&edit(), &EditController::saved);
  ASSERT_TRUE(window_.saveAs(scratch_ / "saved"));
  ASSERT_TRUE(saved.wait(20000));
  EXPECT_FALSE(QFile::exists(file));

  // An autosave the user discards on open is gone, and nothing was applied.
  commitIn(window_, strokeOn(3, Eigen::Vector3f(0.0f, 0.1f, 0.0f)));
  const QString copy = file + QStringLiteral(".kept");
  QFile::remove(copy);
  ASSERT_TRUE(QFile::copy(file, copy));
  {
    std::unique_ptr<MainWindow> next = quietWindow();
    QFile::remove(file);
    ASSERT_TRUE(QFile::copy(copy, file));  // as a crash would have left it
    int asked = 0;
    next->findChild<EditAutosave*>("autosave")->setRecoveryHook([&](const QString&, int) {
      ++asked;
      return false;
    });
    openIn(*next, folder_);
    QTest::qWait(50);  // the question is asked once the window shows the sequence
    EXPECT_EQ(asked, 1);
    EXPECT_EQ(next->editController().history().applied, 0);
    EXPECT_FALSE(QFile::exists(file));
  }
  QFile::remove(copy);
}

}  // namespace
}  // namespace tvm
