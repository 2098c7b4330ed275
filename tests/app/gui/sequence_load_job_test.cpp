// Opening a bad folder while a sequence with unsaved edits is open (issue 17): every input
// that once crashed a reader (support/crash_reproducers.h: an abort, a terabyte allocation,
// undefined behaviour) gives an error message naming the file, in a real window, and the
// sequence that was open keeps its frames, its edit and its undo history.
#include <gtest/gtest.h>

#include <QSignalSpy>

#include "app/gui/editing_fixture.h"
#include "support/crash_reproducers.h"
#include "widgets/sample_sequence.h"

namespace tvm {
namespace {

using test::qpath;
using test::sameBits;
using SequenceLoadJobTest = test::EditingFixture;

TEST_F(SequenceLoadJobTest, CrashReproducersReportAnErrorAndKeepTheEditedSequence) {
  open(test::makeSphereSequence({}));
  // An edit as a user makes it: drag a center.
  QSignalSpy committed(&edit(), &EditController::committed);
  const QPointF at = screenPosition(frontCenter());
  drag(at, at + QPointF(50, -25));
  ASSERT_TRUE(committed.wait(20000)) << errors_.join("; ").toStdString();
  ASSERT_TRUE(errors_.isEmpty()) << errors_.join("; ").toStdString();
  const std::shared_ptr<const Sequence> shown = window_.model().sequence();
  const std::vector<Points> edited = currentVertices();
  ASSERT_EQ(edit().document()->log().size(), 1u);
  ASSERT_TRUE(window_.isWindowModified());

  QSignalSpy failed(&window_, &MainWindow::loadFailed);
  for (const test::CrashReproducer& reproducer : test::crashReproducers()) {
    SCOPED_TRACE(reproducer.name);
    const std::filesystem::path folder = scratch_ / ("bad-" + reproducer.name);
    test::writeReproducer(reproducer, folder);
    const int before = static_cast<int>(errors_.size());
    ASSERT_TRUE(window_.openFolder(qpath(folder)));
    ASSERT_TRUE(failed.wait(20000)) << "no loadFailed for " << reproducer.name;
    ASSERT_EQ(static_cast<int>(errors_.size()), before + 1);
    const std::string message = errors_.back().toStdString();
    EXPECT_NE(message.find(reproducer.badFile), std::string::npos) << message;
    EXPECT_NE(message.find(reproducer.expected), std::string::npos) << message;

    // What was open is still open, edited as it was.
    EXPECT_EQ(window_.model().sequence(), shown);
    EXPECT_EQ(window_.model().folder(), qpath(folder_));
    ASSERT_TRUE(edit().hasSession());
    EXPECT_EQ(edit().document()->log().size(), 1u);
    const std::vector<Points> now = currentVertices();
    ASSERT_EQ(now.size(), edited.size());
    for (size_t f = 0; f < now.size(); ++f)
      EXPECT_TRUE(sameBits(now[f], edited[f])) << "frame " << f;
    EXPECT_TRUE(window_.isWindowModified());
    EXPECT_FALSE(window_.isLoading());
  }
  // And the edit can still be undone.
  EXPECT_TRUE(edit().document()->canUndo());
}

}  // namespace
}  // namespace tvm
