// EditDocument: one history of edits and mask steps. Any mix of commits, paint drags, mask
// operations, undo, redo and jumps is checked bit for bit against the state recorded before
// each step (vertices and centers of every frame, and the mask); the drag API against a
// plain commit of the same stroke; the cap, dirty state, saving with the opened folder's
// log, and the autosave and mask files.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "edit_test_helpers.h"
#include "pipeline/edit/document_files.h"
#include "pipeline/edit/edit_document.h"
#include "pipeline/formats/sequence_loader.h"

namespace tvm {
namespace {

using test::bitIdentical;
using test::pent;

// Everything a step may change, recorded to compare bit for bit.
struct Snapshot {
  std::vector<Points> vertices, centers;
  std::vector<std::vector<Eigen::Quaternionf>> rotations;
  PaintMask mask;
};

Snapshot snapshot(const EditDocument& document) {
  Snapshot s;
  const EditSession& session = document.session();
  for (int f = 0; f < session.frameCount(); ++f) {
    s.vertices.push_back(session.vertices(f));
    s.centers.push_back(session.centers(f));
    s.rotations.push_back(session.centerState(f).rotations);
  }
  s.mask = document.mask();
  return s;
}

bool sameFloats(const std::vector<float>& a, const std::vector<float>& b) {
  // memcmp of an empty vector's null data() is undefined even for 0 bytes.
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}

void expectState(const EditDocument& document, const Snapshot& expected, const std::string& when) {
  const Snapshot now = snapshot(document);
  for (size_t f = 0; f < expected.vertices.size(); ++f) {
    ASSERT_TRUE(bitIdentical(now.vertices[f], expected.vertices[f])) << when << ", frame " << f;
    ASSERT_TRUE(bitIdentical(now.centers[f], expected.centers[f])) << when << ", frame " << f;
    for (size_t c = 0; c < expected.rotations[f].size(); ++c)
      ASSERT_EQ(now.rotations[f][c].coeffs(), expected.rotations[f][c].coeffs())
          << when << ", frame " << f << ", center " << c;
  }
  EXPECT_TRUE(sameFloats(now.mask.weights, expected.mask.weights)) << when;
  EXPECT_EQ(now.mask.locked, expected.mask.locked) << when;
}

Stroke translate(int center, Eigen::Vector3f t, int frame = 0, double radius = 0.4) {
  Stroke s;
  s.frame = frame;
  s.operation = TranslateCenter{center, t};
  s.brush.falloff = Falloff::gaussianRadius(radius);
  return s;
}

std::unique_ptr<EditDocument> pentDocument(SessionSettings settings = {},
                                           std::filesystem::path folder = {}) {
  return std::make_unique<EditDocument>(std::make_unique<EditSession>(pent(), settings),
                                        std::move(folder));
}

// A weight of `value` painted on the centers within `radius` of center `at` in frame 0.
PaintMask painted(const EditDocument& document, int at, float value, float radius) {
  PaintMask mask = document.mask();
  const int k = document.session().centerCount();
  mask.weights = paintedWeights(mask, k);
  const Points& c = *pent().frames[0].centers;
  for (int i = 0; i < k; ++i)
    if ((c.row(i) - c.row(at)).norm() <= radius) mask.weights[i] = value;
  return mask;
}

TEST(EditDocument, UndoAndRedoOfAnyMixOfStepsRestoreTheRecordedStatesBitForBit) {
  TVM_REQUIRE_SHARED(dir, "pent");
  SessionSettings settings;
  settings.blending = Blending::DualQuaternion;
  auto document = pentDocument(settings);
  EditDocument& d = *document;
  const int k = d.session().centerCount();
  std::vector<Snapshot> states{snapshot(d)};  // states[i]: after i steps

  // 1. a paint drag over two positions: one step
  d.beginPaintDrag("Paint weights 0.5");
  ASSERT_TRUE(d.paintDrag(painted(d, 10, 0.5f, 0.3f)));
  ASSERT_TRUE(d.paintDrag(painted(d, 40, 0.5f, 0.3f)));
  EXPECT_FALSE(d.canUndo()) << "no undo while a paint drag is open";
  d.endPaintDrag();
  states.push_back(snapshot(d));
  // 2. an edit with the painted mask
  d.commit(d.strokeOf(3, TranslateCenter{10, Eigen::Vector3f(0.1f, 0.05f, 0)},
                      translate(0, {}).brush, {}));
  states.push_back(snapshot(d));
  // 3. a lock step (Invert locks of none: all locked but the first 100)
  PaintMask locks = d.mask();
  for (int i = 100; i < k; ++i)
    locks.locked.push_back(i);
  ASSERT_TRUE(d.changeMask(locks, "Lock"));
  states.push_back(snapshot(d));
  // 4. a rotation about a point through a drag
  Stroke rotate = d.strokeOf(7, RotateAbout{Eigen::Vector3f::UnitY(), 0.0f, 20, {}},
                             translate(0, {}, 0, 0.8).brush, {});
  rotate.carry.method = CarryMethod::Rigid;
  ASSERT_TRUE(d.beginDrag(rotate));
  d.updateDrag(RotateAbout{Eigen::Vector3f::UnitY(), 0.2f, 20, {}});
  d.updateDrag(RotateAbout{Eigen::Vector3f::UnitY(), 0.6f, 20, {}});
  ASSERT_TRUE(d.commitDrag());
  states.push_back(snapshot(d));
  // 5. Clear weights
  ASSERT_TRUE(d.changeMask({{}, d.mask().locked}, "Clear weights"));
  states.push_back(snapshot(d));
  // 6. a scale
  Stroke scale = translate(0, {}, 12, 0.5);
  scale.operation = ScaleAbout{5, 1.2f};
  d.commit(scale);
  states.push_back(snapshot(d));
  ASSERT_EQ(d.appliedRows(), 6);
  EXPECT_FALSE(bitIdentical(states[6].vertices[12], states[0].vertices[12]));

  // Walk down one step at a time, up again, then jump around.
  for (int i = 5; i >= 0; --i) {
    d.undo();
    expectState(d, states[i], "undo to " + std::to_string(i));
    EXPECT_EQ(d.appliedRows(), i);
  }
  EXPECT_FALSE(d.canUndo());
  for (int i = 1; i <= 6; ++i) {
    d.redo();
    expectState(d, states[i], "redo to " + std::to_string(i));
  }
  EXPECT_FALSE(d.canRedo());
  for (int target : {2, 5, 0, 4, 1, 6, 3}) {
    EXPECT_TRUE(d.goTo(target));
    expectState(d, states[target], "jump to " + std::to_string(target));
  }
  // A new step after undoing clears the redo side, and is itself undone exactly.
  d.goTo(3);
  d.commit(translate(30, Eigen::Vector3f(0, 0, 0.1f), 1));
  EXPECT_FALSE(d.canRedo());
  EXPECT_EQ(d.rows().size(), 4u);
  d.undo();
  expectState(d, states[3], "undo of the new step");
  // The log is the applied edits only, in order: steps 2 and 4 (no mask steps).
  EXPECT_EQ(d.log().size(), 1u);
  d.redo();
  EXPECT_EQ(d.log().size(), 2u);
}

TEST(EditDocument, HistoryRowsNameEachStepAndTheirState) {
  TVM_REQUIRE_SHARED(dir, "pent");
  auto document = pentDocument();
  EditDocument& d = *document;
  ASSERT_TRUE(d.changeMask(painted(d, 10, 0.25f, 0.0f), "Paint weights 0.25"));
  d.commit(translate(4, Eigen::Vector3f(0.1f, 0, 0)));
  d.undo();
  const std::vector<HistoryRow> rows = d.rows();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].text, "Paint weights 0.25 (1 center)");
  EXPECT_EQ(rows[0].state, HistoryRow::State::Done);
  EXPECT_NE(rows[1].text.find("translate center 4"), std::string::npos) << rows[1].text;
  EXPECT_NE(rows[1].text.find("gaussian r 0.4, strength 1"), std::string::npos) << rows[1].text;
  EXPECT_EQ(rows[1].state, HistoryRow::State::Undone);
  // A mask change that changes nothing is no step.
  EXPECT_FALSE(d.changeMask(d.mask(), "Clear locks"));
  EXPECT_EQ(d.rows().size(), 2u);
}

TEST(EditDocument, APaintDragThatEndsWhereItBeganIsNoStepAndCancelPutsTheMaskBack) {
  TVM_REQUIRE_SHARED(dir, "pent");
  auto document = pentDocument();
  EditDocument& d = *document;
  const PaintMask start = painted(d, 3, 0.5f, 0.2f);
  ASSERT_TRUE(d.changeMask(start, "Paint weights 0.5"));
  d.beginPaintDrag("Paint weights 0.5");
  ASSERT_TRUE(d.paintDrag(painted(d, 3, 0.5f, 0.2f)));  // the same centers again
  d.endPaintDrag();
  EXPECT_EQ(d.rows().size(), 1u);
  d.beginPaintDrag("Paint weights 0");
  ASSERT_TRUE(d.paintDrag(painted(d, 30, 0.0f, 0.5f)));
  EXPECT_FALSE(sameFloats(d.mask().weights, start.weights));
  d.cancelPaintDrag();
  EXPECT_TRUE(sameFloats(d.mask().weights, start.weights));
  EXPECT_EQ(d.rows().size(), 1u);
  EXPECT_THROW(d.changeMask({{0.5f}, {}}, "wrong size"), Error);
  EXPECT_THROW(d.restoreMask({{}, {4, 2}}), Error) << "locks must be ascending";
}

TEST(EditDocument, ADragCommitsExactlyWhatAPlainCommitOfItsLastStrokeDoes) {
  TVM_REQUIRE_SHARED(dir, "pent");
  auto dragged = pentDocument();
  auto plain = pentDocument();
  const Stroke last = translate(50, Eigen::Vector3f(0.2f, -0.1f, 0.05f), 9);
  ASSERT_TRUE(dragged->beginDrag(translate(50, Eigen::Vector3f::Zero(), 9)));
  EXPECT_TRUE(bitIdentical(dragged->previewVertices(), dragged->session().vertices(9)));
  dragged->updateDrag(TranslateCenter{50, Eigen::Vector3f(0.05f, 0, 0)});
  dragged->updateDrag(last.operation);
  // The preview is the frame as the commit will leave it; nothing changed yet.
  const Points preview = dragged->previewVertices();
  EXPECT_TRUE(dragged->session().centerState(9).offsets.isZero(0.0f));
  EXPECT_FALSE(dragged->canUndo()) << "no undo while a drag is open";
  ASSERT_TRUE(dragged->commitDrag());
  plain->commit(last);
  expectState(*dragged, snapshot(*plain), "drag vs commit");
  EXPECT_TRUE(bitIdentical(preview, plain->session().vertices(9)));
  // A click without a drag commits nothing; a cancelled drag neither.
  ASSERT_TRUE(dragged->beginDrag(translate(50, Eigen::Vector3f::Zero(), 9)));
  EXPECT_FALSE(dragged->commitDrag());
  ASSERT_TRUE(dragged->beginDrag(translate(51, Eigen::Vector3f::Zero(), 9)));
  dragged->updateDrag(TranslateCenter{51, Eigen::Vector3f(0.3f, 0, 0)});
  dragged->cancelDrag();
  expectState(*dragged, snapshot(*plain), "after a click and a cancelled drag");
  EXPECT_EQ(dragged->rows().size(), 1u);
  // A drag the session rejects closes with an error, the state as it was.
  ASSERT_TRUE(dragged->beginDrag(translate(51, Eigen::Vector3f::Zero(), 9)));
  EXPECT_THROW(dragged->updateDrag(TranslateCenter{100000, Eigen::Vector3f(1, 0, 0)}), Error);
  EXPECT_FALSE(dragged->isDragging());
}

TEST(EditDocument, ACancelledCommitLeavesHistoryAndStateAsTheyWere) {
  TVM_REQUIRE_SHARED(dir, "pent");
  auto document = pentDocument();
  EditDocument& d = *document;
  d.commit(translate(5, Eigen::Vector3f(0.1f, 0.2f, 0)));
  const Snapshot before = snapshot(d);
  int calls = 0;
  const Progress cancel = [&](double, std::string_view) { return ++calls < 3; };
  EXPECT_THROW(d.commit(translate(9, Eigen::Vector3f(0.3f, 0, 0)), cancel), Cancelled);
  expectState(d, before, "after the cancel");
  EXPECT_EQ(d.rows().size(), 1u);
  EXPECT_EQ(d.log().size(), 1u);
  // A replay cancelled in its third stroke keeps the two before it, one step each.
  EditLog log{d.session().settings(),
              {translate(1, {0.1f, 0, 0}), translate(2, {0, 0.1f, 0}), translate(3, {0, 0, 0.1f})},
              {}};
  int replayed = -1;
  double reached = 0;
  const Progress cancelLate = [&](double f, std::string_view) {
    reached = f;
    return f < 0.67;
  };
  EXPECT_THROW(d.replay(log, cancelLate, &replayed), Cancelled);
  EXPECT_EQ(replayed, 2);
  EXPECT_GE(reached, 0.67);
  EXPECT_EQ(d.rows().size(), 3u);
}

TEST(EditDocument, TheCapSettlesOldStepsTheirEditsStayInTheLog) {
  TVM_REQUIRE_SHARED(dir, "pent");
  SessionSettings settings;
  settings.historyBytes = 1;  // keeps only the newest step
  auto document = pentDocument(settings);
  EditDocument& d = *document;
  d.commit(translate(1, Eigen::Vector3f(0.1f, 0, 0)));
  d.commit(translate(2, Eigen::Vector3f(0.1f, 0, 0)));
  ASSERT_EQ(d.rows().size(), 2u);
  EXPECT_EQ(d.rows()[0].state, HistoryRow::State::Settled);
  EXPECT_EQ(d.fixedRows(), 1);
  d.undo();
  EXPECT_FALSE(d.canUndo());
  EXPECT_EQ(d.log().size(), 1u);  // the log still has the first stroke
  EXPECT_FALSE(d.goTo(0)) << "a settled step cannot be undone";
  EXPECT_TRUE(d.isDirty());
}

TEST(EditDocument, SavingMarksItCleanAndAReopenedFolderShowsItsLog) {
  TVM_REQUIRE_SHARED(dir, "pent");
  test::ScratchDir scratch;
  auto document = pentDocument({}, dir);
  EditDocument& d = *document;
  EXPECT_FALSE(d.isDirty());
  ASSERT_TRUE(d.changeMask(painted(d, 10, 0.5f, 0.0f), "Paint weights 0.5"));
  EXPECT_FALSE(d.isDirty()) << "a mask step is no unsaved edit";
  d.commit(translate(4, Eigen::Vector3f(0.1f, 0, 0)));
  d.commit(translate(8, Eigen::Vector3f(0, 0.1f, 0)));
  EXPECT_TRUE(d.isDirty());
  const auto target = scratch / "saved";
  EXPECT_EQ(d.save(target), target);
  EXPECT_FALSE(d.isDirty());
  d.undo();
  EXPECT_TRUE(d.isDirty());
  d.redo();
  EXPECT_FALSE(d.isDirty());
  EXPECT_THROW(d.save(dir / "inside"), Error) << "never into the input folder";

  // The saved folder opens with its two strokes as the opened history; a save of it keeps
  // them as "earlier", so the chain tells its whole story.
  auto reopened =
      std::make_unique<EditDocument>(std::make_unique<EditSession>(loadSequence(target)), target);
  ASSERT_EQ(reopened->rows().size(), 2u);
  EXPECT_EQ(reopened->rows()[0].state, HistoryRow::State::Opened);
  EXPECT_NE(reopened->rows()[0].text.find("translate center 4"), std::string::npos);
  EXPECT_EQ(reopened->fixedRows(), 2);
  EXPECT_FALSE(reopened->isDirty());
  EXPECT_FALSE(reopened->canUndo());
  reopened->commit(translate(12, Eigen::Vector3f(0, 0, 0.1f)));
  reopened->save(scratch / "again");
  const EditLog chain = readEditLog(scratch / "again" / "edits.json");
  ASSERT_EQ(chain.strokes.size(), 1u);
  ASSERT_EQ(chain.earlier.size(), 1u);
  EXPECT_EQ(chain.earlier[0].strokes.size(), 2u);
  // Replaying the newest log on the folder it was made from gives the saved frames.
  const Sequence twice = loadSequence(scratch / "again");
  auto fromSaved = std::make_unique<EditDocument>(
      std::make_unique<EditSession>(loadSequence(target), chain.settings));
  fromSaved->replay(chain);
  for (int f = 0; f < twice.frameCount(); ++f)
    EXPECT_TRUE(bitIdentical(fromSaved->session().vertices(f), twice.frames[f].vertices))
        << "frame " << f;
}

TEST(EditDocument, ADamagedOpenedLogIsReportedAndTheDocumentStillOpens) {
  TVM_REQUIRE_SHARED(dir, "pent");
  test::ScratchDir scratch;
  const auto folder = scratch / "copy";
  std::filesystem::copy(dir, folder, std::filesystem::copy_options::recursive);
  { std::ofstream(folder / "edits.json") << "{ torn"; }
  EditDocument d(std::make_unique<EditSession>(pent()), folder);
  EXPECT_NE(d.openedLogProblem().find("edits.json"), std::string::npos) << d.openedLogProblem();
  EXPECT_TRUE(d.rows().empty());
}

TEST(DocumentFiles, AutosaveAndMaskReadBackBitForBitAndOnlyForTheirFolder) {
  TVM_REQUIRE_SHARED(dir, "pent");
  test::ScratchDir scratch;
  auto document = pentDocument({}, dir);
  EditDocument& d = *document;
  PaintMask mask = painted(d, 10, 0.3f, 0.3f);
  mask.weights[0] = 0.1f;  // not exactly representable as a short decimal
  mask.locked = {2, 7, 99};
  ASSERT_TRUE(d.changeMask(mask, "Paint weights 0.3"));
  d.commit(d.strokeOf(0, TranslateCenter{4, Eigen::Vector3f(0.1234567f, 0, 0)},
                      translate(0, {}).brush, {}));
  const auto autosave = scratch / "app" / "autosave" / "a.json";
  writeAutosave(autosave, dir, d.editLog());
  const std::optional<EditLog> back = readAutosave(autosave, dir);
  ASSERT_TRUE(back);
  ASSERT_EQ(back->strokes.size(), 1u);
  EXPECT_TRUE(sameFloats(back->strokes[0].brush.paint, mask.weights));
  EXPECT_FALSE(readAutosave(autosave, scratch.path())) << "another folder's autosave";
  const auto maskFile = scratch / "app" / "a.mask.json";
  writeMaskFile(maskFile, dir, d.mask());
  const std::optional<PaintMask> maskBack = readMaskFile(maskFile, dir, d.session().centerCount());
  ASSERT_TRUE(maskBack);
  EXPECT_TRUE(sameFloats(maskBack->weights, mask.weights));
  EXPECT_EQ(maskBack->locked, mask.locked);
  EXPECT_FALSE(readMaskFile(maskFile, dir, 50)) << "a mask of other centers";
  { std::ofstream(maskFile) << "{\"input_folder\": 1"; }
  EXPECT_FALSE(readMaskFile(maskFile, dir, d.session().centerCount())) << "a torn file";
  writeMaskFile(maskFile, dir, {});
  EXPECT_FALSE(std::filesystem::exists(maskFile)) << "an empty mask removes its file";
}

}  // namespace
}  // namespace tvm
