// EditSession::preview's centers: in the previewed frame they are where the commit puts them
// (bit for bit), and the pivot of a rotation or scale stays put — closed forms on pent.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "edit_test_helpers.h"
#include "pipeline/edit/edit_session.h"

namespace tvm {
namespace {

TEST(EditPreviewCenters, PreviewCentersAreTheCommittedOnesAndTurnAboutThePivot) {
  TVM_REQUIRE_SHARED(dir, "pent");
  EditSession session(test::pent());
  const int pivot = 10, frame = 3;
  for (const Operation& operation :
       {Operation(RotateAbout{Eigen::Vector3f::UnitZ(), 0.5f, pivot, Eigen::Vector3f::Zero()}),
        Operation(ScaleAbout{pivot, 1.3f}),
        Operation(TranslateCenter{pivot, Eigen::Vector3f(0.0f, 0.1f, 0.0f)})}) {
    Stroke stroke;
    stroke.frame = frame;
    stroke.operation = operation;
    stroke.brush.falloff = Falloff::constant();
    const Points before = session.centers(frame);
    Points previewed;
    const Points vertices = session.preview(frame, stroke, &previewed);
    // Constant brush: the whole frame moves rigidly (or scales) about the pivot.
    const Eigen::Vector3f p = before.row(pivot).transpose();
    for (int k = 0; k < before.rows(); ++k) {
      const Eigen::Vector3f c = before.row(k).transpose();
      Eigen::Vector3f expected = c;
      if (std::holds_alternative<RotateAbout>(operation))
        expected = p + Eigen::AngleAxisf(0.5f, Eigen::Vector3f::UnitZ()) * (c - p);
      else if (std::holds_alternative<ScaleAbout>(operation))
        expected = p + 1.3f * (c - p);
      else
        expected = c + Eigen::Vector3f(0.0f, 0.1f, 0.0f);
      EXPECT_LT((previewed.row(k).transpose() - expected).norm(), 1e-4f) << "center " << k;
    }
    const EditStep step = session.commit(stroke);
    EXPECT_TRUE(test::bitIdentical(session.centers(frame), previewed));
    EXPECT_TRUE(test::bitIdentical(session.vertices(frame), vertices));
    session.apply(step, false);
  }
}

}  // namespace
}  // namespace tvm
