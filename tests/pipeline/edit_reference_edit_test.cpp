// The reference editor's dual-quaternion edits of pent (data/pent/edits): the effectors
// (the top layer of centers) carry the top of the prism with them, the anchors (the bottom
// layer, identity) keep the bottom where it was.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "edit_test_helpers.h"
#include "pipeline/edit/edit_session.h"
#include "pipeline/edit/frame_binding.h"
#include "pipeline/edit/reference_edit_file.h"

namespace tvm {
namespace {

using test::pent;

struct Case {
  const char* suffix;
  BindingWeights weights;
  Blending blending;
};

class EditReferenceEdit : public ::testing::TestWithParam<Case> {};

TEST_P(EditReferenceEdit, TopFollowsTheEffectorsAndBottomStaysFixed) {
  TVM_REQUIRE_SHARED(dir, "pent/edits");
  const Case c = GetParam();
  const std::string s = c.suffix;
  const RigidPerCenter op = readReferenceEdit(dir / ("indices" + s + ".txt"),
                                              dir / ("transformations" + s + ".txt"), 1000);
  // The effectors' motion (all effectors of one file share it).
  DualQuaternion motion;
  for (const DualQuaternion& q : op.motions)
    if (!q.dual.coeffs().isZero(0.0f) || q.real.w() != 1.0f) motion = q.normalized();
  const RigidTransform m = motion.toRigid();
  const float angle = Eigen::AngleAxisf(m.rotation).angle();

  SessionSettings settings;
  settings.binding.weights = c.weights;
  settings.blending = c.blending;
  EditSession session(pent(), settings);
  Stroke stroke;
  stroke.operation = op;
  // Free centers (neither effector nor anchor) blend the listed motions by this falloff;
  // compact, so those near the anchors stay exactly still.
  stroke.brush.falloff = Falloff::wendland(0.8);
  session.commit(stroke);

  const Points& v0 = pent().frames[0].vertices;
  const Points& v = session.vertices(0);
  const Points& c0 = *pent().frames[0].centers;
  const FrameBinding& b = session.binding(0);
  int top = 0, bottom = 0;
  for (int i = 0; i < v0.rows(); ++i) {
    const Eigen::Vector3f p = v0.row(i).transpose();
    if (p.y() > 1.97f) {
      ++top;
      const Eigen::Vector3f expected = m.rotation * p + m.translation;
      // Dual quaternions reproduce a common rigid motion up to float rounding (coordinates
      // ≤ 2, a few dozen operations: 1e-4 is ~400 ulps). Linear blending of translations
      // cannot turn a vertex: its error is bounded by |R − I| times the distance to the
      // farthest bound center, |R − I| = 2 sin(θ/2).
      float tolerance = 1e-4f;
      if (c.blending == Blending::Linear) {
        float reach = 0;
        for (int32_t k : b.centersOf(i))
          reach = std::max(reach, (c0.row(k) - v0.row(i)).norm());
        tolerance += 2.0f * std::sin(angle / 2) * reach;
      }
      EXPECT_LT((v.row(i).transpose() - expected).norm(), tolerance) << "top vertex " << i;
    } else if (p.y() < 0.03f) {
      ++bottom;
      EXPECT_TRUE((v.row(i).array() == v0.row(i).array()).all()) << "bottom vertex " << i;
    }
  }
  EXPECT_GT(top, 50);
  EXPECT_GT(bottom, 50);
  // The anchors never move, in any frame, so the bottom stays put everywhere.
  for (int f = 0; f < session.frameCount(); f += 7)
    for (int i = 0; i < pent().frames[f].vertices.rows(); ++i)
      if (pent().frames[f].vertices(i, 1) < 0.03f) {
        ASSERT_TRUE(
            (session.vertices(f).row(i).array() == pent().frames[f].vertices.row(i).array()).all())
            << f << " " << i;
      }
}

INSTANTIATE_TEST_SUITE_P(
    NumberedEdits, EditReferenceEdit,
    ::testing::Values(Case{"_1", BindingWeights::Published, Blending::DualQuaternion},
                      Case{"_2", BindingWeights::Published, Blending::DualQuaternion},
                      Case{"_3", BindingWeights::Published, Blending::DualQuaternion},
                      Case{"_2", BindingWeights::Softmin, Blending::DualQuaternion},
                      Case{"_3", BindingWeights::Softmin, Blending::Linear},
                      Case{"", BindingWeights::Softmin, Blending::DualQuaternion}));

TEST(EditReferenceEditFile, ReadsTheFormatAndReportsBadLines) {
  test::ScratchDir dir;
  {
    std::ofstream(dir / "i.txt") << "1\n2\n";
    std::ofstream(dir / "t.txt") << "0;0;0;1;0;0;0;0\n0;0;0;1;0.5;0;0;0\n0;-1;0;0;0;0;0;0\n";
  }
  const RigidPerCenter op = readReferenceEdit(dir / "i.txt", dir / "t.txt", 3);
  ASSERT_EQ(op.centers, (std::vector<int32_t>{1, 2}));
  EXPECT_LT((op.motions[0].translation() - Eigen::Vector3f(1, 0, 0)).norm(), 1e-6f);
  EXPECT_EQ(op.motions[1].real.y(), -1.0f);
  EXPECT_THROW(readReferenceEdit(dir / "i.txt", dir / "t.txt", 4), Error);  // not one per center
  { std::ofstream(dir / "bad.txt") << "0;0;0;1;0;0;0;0\n0;0;x;1;0;0;0;0\n0;0;0;1;0;0;0;0\n"; }
  try {
    readReferenceEdit(dir / "i.txt", dir / "bad.txt", 3);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.txt' line 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tvm
