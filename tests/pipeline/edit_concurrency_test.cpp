// The overlap the workstation makes, checked: it binds every frame ahead on one worker
// (EditSession::bindAll) while a commit, its undo and redo run on another, and the GUI thread
// reads the brush's affinity falloff (EditSession::affinity, trajectoryAffinity) and previews
// a frame — the calls edit_session.h and frame_binding.h let overlap. What comes out is what
// the same calls give one after another, bit for bit; under the tsan preset ThreadSanitizer
// checks the overlap itself.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <span>
#include <thread>
#include <vector>

#include "pipeline/edit/affinity.h"
#include "pipeline/edit/edit_session.h"
#include "pipeline/edit/frame_binding.h"
#include "pipeline/edit/surface_binding.h"
#include "pipeline/edit_test_helpers.h"

namespace tvm {
namespace {

using test::bitIdentical;

// A cloud of surface points and centers turning about y and drifting along x, frame by frame:
// a sequence with perfectly tracked centers (and a token triangle per frame).
Sequence turningCloud(int frames, int vertices, int centers) {
  const Points v0 = test::randomPoints(vertices, 11);
  const Points c0 = test::randomPoints(centers, 12, 0.8f);
  Sequence s;
  s.name = "turning cloud";
  s.frames.resize(frames);
  for (int f = 0; f < frames; ++f) {
    const Eigen::Matrix3f r =
        Eigen::AngleAxisf(0.05f * static_cast<float>(f), Eigen::Vector3f::UnitY())
            .toRotationMatrix();
    const Eigen::RowVector3f t(0.02f * static_cast<float>(f), 0.0f, 0.0f);
    s.frames[f].vertices = (v0 * r.transpose()).rowwise() + t;
    s.frames[f].centers = Points((c0 * r.transpose()).rowwise() + t);
    s.frames[f].triangles = Triangles(1, 3);
    s.frames[f].triangles << 0, 1, 2;
  }
  return s;
}

Stroke strokeOn(const EditSession& session, int frame, int center) {
  Stroke stroke;
  stroke.frame = frame;
  stroke.operation = TranslateCenter{center, Eigen::Vector3f(0.05f, 0.02f, -0.01f)};
  stroke.brush.falloff = Falloff::gaussianRadius(3 * session.trajectoryAffinity().spacing());
  stroke.brush.affinityAware = true;  // the commit reads affinity too
  return stroke;
}

std::vector<Points> allVertices(const EditSession& session) {
  std::vector<Points> out;
  for (int f = 0; f < session.frameCount(); ++f)
    out.push_back(session.vertices(f));
  return out;
}

TEST(EditConcurrency, BindingAheadAndAffinityReadsOverlapCommitsAndUndo) {
  const Sequence sequence = turningCloud(24, 6000, 150);
  const int frame = 12, effector = 40, other = 90;

  // One call after another: the reference.
  std::vector<Points> committed, undone, redone;
  std::vector<float> affinityOfOther;
  Points preview;
  {
    EditSession serial(sequence);
    const Stroke stroke = strokeOn(serial, frame, effector);
    preview = serial.preview(frame, stroke);
    const EditStep step = serial.commit(stroke);
    committed = allVertices(serial);
    serial.apply(step, false);
    undone = allVertices(serial);
    serial.apply(step, true);
    redone = allVertices(serial);
    const auto row = serial.affinity(other);
    affinityOfOther.assign(row.begin(), row.end());
  }

  // Overlapped, the way the GUI runs them: a binding worker from the start, the GUI thread
  // reading affinity throughout, this thread previewing, then committing, undoing and
  // redoing (the commit worker).
  EditSession session(sequence);
  const Stroke stroke = strokeOn(session, frame, effector);
  std::atomic<bool> done{false};
  std::atomic<int> reads{0};
  std::thread binder([&] { session.bindAll(); });
  std::thread gui([&] {
    std::vector<float> seen;
    do {
      for (int e : {other, effector, (reads.load() * 7) % 150}) {
        const auto row = session.affinity(e);
        seen.assign(row.begin(), row.end());
      }
      EXPECT_GT(session.trajectoryAffinity().spacing(), 0.0);
      EXPECT_EQ(session.centerCount(), 150);
      ++reads;
    } while (!done.load());
    const auto row = session.affinity(other);
    EXPECT_TRUE(std::equal(row.begin(), row.end(), affinityOfOther.begin(), affinityOfOther.end()));
  });
  EXPECT_TRUE(bitIdentical(session.preview(frame, stroke), preview));
  const EditStep step = session.commit(stroke);
  const std::vector<Points> afterCommit = allVertices(session);
  session.apply(step, false);
  const std::vector<Points> afterUndo = allVertices(session);
  session.apply(step, true);
  const std::vector<Points> afterRedo = allVertices(session);
  done = true;
  gui.join();
  binder.join();

  EXPECT_GT(reads.load(), 0);
  for (int f = 0; f < session.frameCount(); ++f) {
    EXPECT_TRUE(bitIdentical(afterCommit[f], committed[f])) << "frame " << f;
    EXPECT_TRUE(bitIdentical(afterUndo[f], undone[f])) << "frame " << f;
    EXPECT_TRUE(bitIdentical(afterUndo[f], sequence.frames[f].vertices)) << "frame " << f;
    EXPECT_TRUE(bitIdentical(afterRedo[f], redone[f])) << "frame " << f;
    EXPECT_TRUE(session.laidOut(f)) << "frame " << f;  // bindAll ran through
  }
  // The edit moved something, so the comparison above is not of untouched frames only.
  EXPECT_FALSE(bitIdentical(committed[frame], sequence.frames[frame].vertices));
}

// One frame's binding used from several threads at once: bindAll on one, edits visiting the
// touched vertices (laying the frame out, binding what they reach) on two others; every
// visit gives what the whole-frame binding gives.
TEST(EditConcurrency, OneFramesBindingServesThreadsAtOnce) {
  const Points centers = test::randomPoints(200, 21, 0.8f);
  const Points vertices = test::randomPoints(20000, 22);
  BindingSettings settings;
  settings.neighbors = 0;  // automatic, the GUI's default
  const SurfaceBinding whole = bindSurface(vertices, centers, settings);
  const FrameBinding binding(vertices, centers, settings);
  auto visitAll = [&](int seed, std::atomic<int>& wrong) {
    std::vector<char> moved(centers.rows(), 0);
    std::vector<int32_t> list;
    for (int c = seed; c < centers.rows(); c += 7) {
      moved[c] = 1;
      list.push_back(c);
    }
    binding.forEachTouched(
        moved, list, [&](int32_t v, std::span<const int32_t> c, std::span<const float> w) {
          const bool same =
              std::equal(c.begin(), c.end(), whole.centersOf(v).begin(),
                         whole.centersOf(v).end()) &&
              std::equal(w.begin(), w.end(), whole.weightsOf(v).begin(), whole.weightsOf(v).end());
          if (!same) ++wrong;
        });
  };
  std::atomic<int> wrong{0};
  {
    // A first visit scans (no layout); then one thread binds all while two visit.
    visitAll(0, wrong);
    std::thread binder([&] { binding.bindAll(); });
    std::thread a([&] { visitAll(1, wrong); });
    std::thread b([&] { visitAll(2, wrong); });
    (void)binding.centersOf(5);  // lays out and binds one block, on this thread
    binder.join();
    a.join();
    b.join();
  }
  EXPECT_EQ(wrong.load(), 0);
  EXPECT_TRUE(binding.fullyBound());
  for (int v = 0; v < vertices.rows(); v += 97) {
    const auto c = binding.centersOf(v);
    ASSERT_TRUE(
        std::equal(c.begin(), c.end(), whole.centersOf(v).begin(), whole.centersOf(v).end()));
  }
}

}  // namespace
}  // namespace tvm
