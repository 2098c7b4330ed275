// EditSession on pent: exactness (zero edit, common shift, locks), applying a step back and
// forth, cancel, preview and log replay — all checked bit for bit or against closed forms.
// The history around the session is the document's (edit_document_test.cpp).
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>

#include "edit_test_helpers.h"
#include "pipeline/edit/edit_document.h"
#include "pipeline/edit/edit_log.h"
#include "pipeline/edit/edit_session.h"
#include "pipeline/edit/frame_binding.h"

namespace tvm {
namespace {

using test::bitIdentical;
using test::pent;

std::vector<Points> allVertices(const EditSession& s) {
  std::vector<Points> v;
  for (int f = 0; f < s.frameCount(); ++f)
    v.push_back(s.vertices(f));
  return v;
}

void expectSameVertices(const EditSession& s, const std::vector<Points>& expected) {
  for (int f = 0; f < s.frameCount(); ++f)
    EXPECT_TRUE(bitIdentical(s.vertices(f), expected[f])) << "frame " << f;
}

std::vector<SessionSettings> everyWeighting() {
  std::vector<SessionSettings> all;
  for (BindingWeights w : {BindingWeights::LinearDistance, BindingWeights::Softmin})
    for (int k : {8, 0})
      for (Blending b : {Blending::Linear, Blending::DualQuaternion}) {
        SessionSettings s;
        s.binding.weights = w;
        s.binding.neighbors = k;
        s.blending = b;
        all.push_back(s);
      }
  return all;
}

Stroke translate(int center, Eigen::Vector3f t, double radius = 0.4) {
  Stroke s;
  s.operation = TranslateCenter{center, t};
  s.brush.falloff = Falloff::gaussianRadius(radius);
  return s;
}

TEST(EditSession, ZeroEditLeavesEveryVertexBitIdentical) {
  TVM_REQUIRE_SHARED(dir, "pent");
  std::vector<Points> original;
  for (const Frame& f : pent().frames)
    original.push_back(f.vertices);
  for (const SessionSettings& settings : {everyWeighting()[0], everyWeighting()[7]}) {
    EditSession session(pent(), settings);
    // Each commit hands back what it changed: nothing at all.
    EXPECT_TRUE(session.commit(translate(10, Eigen::Vector3f::Zero())).frames.empty());
    Stroke rotate;
    rotate.operation = RotateAbout{Eigen::Vector3f::UnitY(), 0.0f, 10, Eigen::Vector3f::Zero()};
    EXPECT_TRUE(session.commit(rotate).frames.empty());
    Stroke scale;
    scale.operation = ScaleAbout{20, 1.0f};
    EXPECT_TRUE(session.commit(scale).frames.empty());
    expectSameVertices(session, original);
  }
}

TEST(EditSession, MovingAllCentersByOneVectorMovesEveryVertexByExactlyThatVector) {
  TVM_REQUIRE_SHARED(dir, "pent");
  for (const SessionSettings& settings : everyWeighting()) {
    EditSession session(pent(), settings);
    Stroke s = translate(0, Eigen::Vector3f(0.3f, -0.2f, 0.1f));
    s.brush.falloff = Falloff::constant();
    session.commit(s);
    for (int f = 0; f < session.frameCount(); ++f) {
      const Points& offsets = session.centerState(f).offsets;
      const Eigen::RowVector3f t = offsets.row(0);
      ASSERT_TRUE((offsets.rowwise() - t).isZero(0.0f)) << "frame " << f;
      Points expected = pent().frames[f].vertices;
      expected.rowwise() += t;
      EXPECT_TRUE(bitIdentical(session.vertices(f), expected))
          << "frame " << f << " weights " << toString(settings.binding.weights) << " k "
          << settings.binding.neighbors << " " << toString(settings.blending);
    }
  }
}

TEST(EditSession, LockedCentersStayPut) {
  TVM_REQUIRE_SHARED(dir, "pent");
  EditSession session(pent());
  const Points& c0 = *pent().frames[0].centers;
  Stroke s = translate(0, Eigen::Vector3f(0.2f, 0.3f, 0.0f), 5.0);
  for (int i = 0; i < c0.rows(); ++i)
    if (c0(i, 1) < 1.0f && i != 0) s.brush.locked.push_back(i);
  session.commit(s);
  for (int f = 0; f < session.frameCount(); ++f) {
    for (int32_t c : s.brush.locked)
      ASSERT_TRUE(session.centerState(f).offsets.row(c).isZero(0.0f)) << f << " " << c;
    // Vertices bound only to locked centers did not move at all.
    const FrameBinding& b = session.binding(f);
    std::vector<char> locked(c0.rows(), 0);
    for (int32_t c : s.brush.locked)
      locked[c] = 1;
    for (int v = 0; v < b.vertexCount(); ++v) {
      bool onlyLocked = true;
      for (int32_t c : b.centersOf(v))
        onlyLocked = onlyLocked && locked[c];
      if (onlyLocked) {
        ASSERT_TRUE(
            (session.vertices(f).row(v).array() == pent().frames[f].vertices.row(v).array()).all());
      }
    }
  }
}

TEST(EditSession, CommitEqualsDeformingWithTheWholeBinding) {
  // The session binds only what a stroke reaches (scanning frames it has no binding for,
  // or the blocks near moved centers of laid out ones, and in them only vertices a distance
  // bound cannot prove unaffected); the result must be bit for bit the deformation with
  // every vertex bound at once (bindSurface, per-vertex grid search) — with every frame
  // cold, every frame bound first, and every other frame bound between two commits.
  TVM_REQUIRE_SHARED(dir, "pent");
  const Sequence& seq = pent();
  enum class Warm { None, All, Between };
  for (const SessionSettings& settings : everyWeighting())
    for (Warm warm : {Warm::None, Warm::All, Warm::Between}) {
      EditSession session(seq, settings);
      if (warm == Warm::All) session.bindAll();
      session.commit(translate(10, Eigen::Vector3f(0.05f, 0.1f, -0.02f), 0.3));
      if (warm == Warm::Between)
        for (int f = 1; f < session.frameCount(); f += 2)
          session.binding(f);
      session.commit(translate(200, Eigen::Vector3f(-0.04f, 0.0f, 0.06f), 0.25));
      for (int f = 0; f < session.frameCount(); f += 7) {
        const Frame& frame = seq.frames[f];
        const SurfaceBinding whole = bindSurface(frame.vertices, *frame.centers, settings.binding);
        const CenterState& state = session.centerState(f);
        Points expected(frame.vertices.rows(), 3);
        deformVertices(frame.vertices, whole, state, centerMotions(*frame.centers, state),
                       settings.blending, {}, expected);
        EXPECT_TRUE(bitIdentical(session.vertices(f), expected))
            << "frame " << f << ", warm " << static_cast<int>(warm);
      }
    }
}

TEST(EditSession, ApplyingAStepBackAndForthIsBitIdentical) {
  TVM_REQUIRE_SHARED(dir, "pent");
  SessionSettings settings;
  settings.blending = Blending::DualQuaternion;
  settings.binding.weights = BindingWeights::Softmin;
  EditSession session(pent(), settings);
  const auto v0 = allVertices(session);
  const EditStep first = session.commit(translate(5, Eigen::Vector3f(0.1f, 0.2f, 0.0f)));
  const auto v1 = allVertices(session);
  Stroke rotate;
  rotate.operation = RotateAbout{Eigen::Vector3f(1, 1, 0), 0.7f, -1, Eigen::Vector3f(0, 1.5f, 0)};
  rotate.brush.falloff = Falloff::wendland(0.8);
  rotate.carry.method = CarryMethod::Rigid;
  const EditStep second = session.commit(rotate);
  const auto v2 = allVertices(session);
  EXPECT_FALSE(bitIdentical(v2[3], v1[3]));
  session.apply(second, false);
  expectSameVertices(session, v1);
  session.apply(first, false);
  expectSameVertices(session, v0);
  for (int f = 0; f < session.frameCount(); ++f) {
    EXPECT_TRUE(session.centerState(f).offsets.isZero(0.0f));
    for (const auto& q : session.centerState(f).rotations)
      EXPECT_EQ(q.coeffs(), Eigen::Quaternionf::Identity().coeffs());
  }
  session.apply(first, true);
  expectSameVertices(session, v1);
  session.apply(second, true);
  expectSameVertices(session, v2);
}

TEST(EditSession, CancelLeavesTheStateAsItWas) {
  TVM_REQUIRE_SHARED(dir, "pent");
  EditSession session(pent());
  session.commit(translate(5, Eigen::Vector3f(0.1f, 0.2f, 0.0f)));
  const auto before = allVertices(session);
  std::vector<CenterState> centersBefore;
  for (int f = 0; f < session.frameCount(); ++f)
    centersBefore.push_back(session.centerState(f));
  // Cancelled at each progress report: while spreading, and while deforming after some
  // frames' centers were already moved (50 frames are staged in chunks of 32).
  for (int cancelAt = 2; cancelAt <= 5; ++cancelAt) {
    int calls = 0;
    const Progress cancel = [&](double, std::string_view) { return ++calls < cancelAt; };
    EXPECT_THROW(session.commit(translate(9, Eigen::Vector3f(0.3f, 0, 0)), cancel), Cancelled);
    EXPECT_EQ(calls, cancelAt);
    expectSameVertices(session, before);
    for (int f = 0; f < session.frameCount(); ++f) {
      ASSERT_TRUE(bitIdentical(session.centerState(f).offsets, centersBefore[f].offsets))
          << "frame " << f << ", cancelled at report " << cancelAt;
      ASSERT_EQ(session.centerState(f).rotations.size(), centersBefore[f].rotations.size());
      for (size_t c = 0; c < centersBefore[f].rotations.size(); ++c)
        ASSERT_EQ(session.centerState(f).rotations[c].coeffs(),
                  centersBefore[f].rotations[c].coeffs());
    }
  }
}

TEST(EditSession, PreviewIsTheCommitOfOneFrameAndChangesNothing) {
  TVM_REQUIRE_SHARED(dir, "pent");
  EditSession session(pent());
  const Stroke s = translate(42, Eigen::Vector3f(0.1f, -0.1f, 0.2f));
  const auto before = allVertices(session);
  const Points p0 = session.preview(0, s);
  const Points p9 = session.preview(9, s);
  expectSameVertices(session, before);
  for (int f = 0; f < session.frameCount(); ++f)
    ASSERT_TRUE(session.centerState(f).offsets.isZero(0.0f)) << "frame " << f;
  session.commit(s);
  EXPECT_TRUE(bitIdentical(p0, session.vertices(0)));
  EXPECT_TRUE(bitIdentical(p9, session.vertices(9)));
}

TEST(EditSession, CommitTimingsSplitTheCommitsWallTimeByStage) {
  TVM_REQUIRE_SHARED(dir, "pent");
  EditSession session(pent());
  EXPECT_EQ(session.lastCommitTimings().total(), 0.0);
  const auto start = std::chrono::steady_clock::now();
  session.commit(translate(10, Eigen::Vector3f(0.1f, 0, 0)));
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const CommitTimings first = session.lastCommitTimings();
  for (double stage : {first.carry, first.spread, first.surface})
    EXPECT_GE(stage, 0.0);
  EXPECT_GT(first.surface, 0.0);  // the first commit binds and moves surfaces
  EXPECT_LE(first.total(), wall);
  // A cancelled commit keeps the last successful commit's figures.
  int calls = 0;
  const Progress cancelAtOnce = [&](double, std::string_view) { return ++calls < 3; };
  EXPECT_THROW(session.commit(translate(11, Eigen::Vector3f(0, 0.1f, 0)), cancelAtOnce), Cancelled);
  EXPECT_EQ(session.lastCommitTimings().total(), first.total());
}

TEST(EditSession, RejectsStrokesThatDoNotFit) {
  TVM_REQUIRE_SHARED(dir, "pent");
  EditSession session(pent());
  EXPECT_THROW(session.commit(translate(1000, Eigen::Vector3f(1, 0, 0))), Error);
  Stroke s = translate(1, Eigen::Vector3f(1, 0, 0));
  s.frame = 50;
  EXPECT_THROW(session.commit(s), Error);
  s.frame = 0;
  s.brush.paint = {0.5f};
  EXPECT_THROW(session.commit(s), Error);
  for (int f = 0; f < session.frameCount(); ++f)
    ASSERT_TRUE(session.centerState(f).offsets.isZero(0.0f)) << "frame " << f;
}

TEST(EditLog, ReplayGivesBitIdenticalVertices) {
  TVM_REQUIRE_SHARED(dir, "pent");
  SessionSettings settings;
  settings.blending = Blending::DualQuaternion;
  settings.binding.neighbors = 0;
  settings.binding.weights = BindingWeights::Softmin;
  EditDocument document(std::make_unique<EditSession>(pent(), settings));
  const EditSession& session = document.session();
  Stroke a = translate(3, Eigen::Vector3f(0.1234567f, 0.2f, -0.3f), 0.37);
  a.brush.anisotropy = elongatedAlong(Eigen::Vector3f(0, 1, 0), 3.0f);
  a.carry.window = {WindowShape::SmoothBump, 7.5};
  document.commit(a);
  Stroke b;
  b.frame = 11;
  b.operation = RotateAbout{Eigen::Vector3f(0.2f, 1, 0.1f), -0.9f, 77, Eigen::Vector3f::Zero()};
  b.brush.falloff = Falloff::wendland(0.6);
  b.brush.strength = 0.8f;
  b.carry.method = CarryMethod::Rigid;
  b.carry.neighbors = 12;
  document.commit(b);
  Stroke c;
  c.frame = 20;
  c.operation = ScaleAbout{300, 1.3f};
  c.brush.falloff = Falloff::hard(0.3);
  c.brush.affinityAware = true;
  c.brush.paint.assign(session.centerCount(), 0.75f);
  document.commit(c);
  Stroke d;
  d.operation = TranslateCenters{{1, 2, 3, 400}, Eigen::Vector3f(0, 0.05f, 0)};
  d.carry.window = {WindowShape::Gaussian, 3};
  document.commit(d);

  test::ScratchDir scratch;
  writeEditLog(scratch / "edits.json", document.editLog());
  const EditLog log = readEditLog(scratch / "edits.json");
  ASSERT_EQ(log.strokes.size(), 4u);
  EditDocument again(std::make_unique<EditSession>(pent(), log.settings));
  again.replay(log);
  expectSameVertices(again.session(), allVertices(session));
}

TEST(EditLog, RejectsMalformedLogsWithTheFileName) {
  test::ScratchDir scratch;
  { std::ofstream(scratch / "bad.json") << "{\"format\": \"tvm-edit-log\", \"version\": 1}"; }
  try {
    readEditLog(scratch / "bad.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos);
  }
}

// The log is replaced whole: rewriting it leaves exactly the new log and no temporary beside
// it; a log that cannot be written is an error naming the file.
TEST(EditLog, IsWrittenWholeOrNotAtAll) {
  test::ScratchDir scratch;
  const auto file = scratch / "edits.json";
  { std::ofstream(file) << "an older, longer file that must not leave a tail behind\n"; }
  Stroke stroke;
  stroke.operation = TranslateCenter{3, Eigen::Vector3f(0.1f, 0.0f, 0.0f)};
  writeEditLog(file, EditLog{SessionSettings{}, {stroke}, {}});
  const EditLog back = readEditLog(file);
  ASSERT_EQ(back.strokes.size(), 1u);
  EXPECT_EQ(std::get<TranslateCenter>(back.strokes[0].operation).center, 3);
  int entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(scratch.path())) {
    (void)entry;
    ++entries;
  }
  EXPECT_EQ(entries, 1);
  const auto missing = scratch / "no-such-folder" / "edits.json";
  try {
    writeEditLog(missing, EditLog{SessionSettings{}, {stroke}, {}});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos);
  }
}

}  // namespace
}  // namespace tvm
