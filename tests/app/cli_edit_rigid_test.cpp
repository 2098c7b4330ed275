// `tvm edit --rigid` (the VR grab's operation) as a user runs it: with a constant falloff every
// center of the edited frame makes the closed-form rigid motion x ↦ c + R (x − c) + t about
// the grabbed center c; with the default brush the grabbed center lands on c + t; and the
// folder it writes is bit for bit what the edit document's own commit of the same
// RigidEffector makes. A zero axis is refused with a message.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "app/rod_sequence.h"
#include "pipeline/edit/edit_document.h"
#include "pipeline/formats/sequence_loader.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

using test::runCommand;

constexpr double kPi = 3.14159265358979323846;

bool sameBits(const Points& a, const Points& b) {
  return a.rows() == b.rows() && (a.array() == b.array()).all();
}

std::vector<std::string> rigid(const std::filesystem::path& in, const std::filesystem::path& out,
                               std::vector<std::string> more) {
  std::vector<std::string> command = {TVM_CLI, "edit",  in.string(),  "--rigid", "1", "0",
                                      "0.02",  "0.03",  "-0.01",      "0",       "0", "1",
                                      "30",    "--out", out.string(), "--quiet"};
  command.insert(command.end(), more.begin(), more.end());
  return command;
}

TEST(CliEditRigid, AConstantBrushMovesTheEditedFrameRigidlyAboutTheGrabbedCenter) {
  test::ScratchDir dir;
  test::writeRodSequence(dir / "rod", 4, true);
  const auto r = runCommand(rigid(dir / "rod", dir / "a", {"--falloff", "constant"}));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Sequence before = loadSequence(dir / "rod");
  const Sequence after = loadSequence(dir / "a");
  // x ↦ c + R (x − c) + t, R 30° about +z, c the center 1 of frame 0, in double.
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(30 * kPi / 180, Eigen::Vector3d::UnitZ()).matrix();
  const Eigen::Vector3d t(0.02, 0.03, -0.01);
  const Points& c0 = *before.frames[0].centers;
  const Eigen::Vector3d c = c0.row(1).transpose().cast<double>();
  for (int i = 0; i < c0.rows(); ++i) {
    const Eigen::Vector3d x = c0.row(i).transpose().cast<double>();
    const Eigen::Vector3d expected = c + turn * (x - c) + t;
    const Eigen::Vector3d got = after.frames[0].centers->row(i).transpose().cast<double>();
    EXPECT_LT((got - expected).norm(), 1e-6)
        << "center " << i << ": " << got.transpose() << ", expected " << expected.transpose();
  }
}

TEST(CliEditRigid, TheFolderIsTheEditDocumentsCommitOfTheSameRigidEffector) {
  test::ScratchDir dir;
  test::writeRodSequence(dir / "rod", 4, true);
  const auto r = runCommand(rigid(dir / "rod", dir / "a", {"--radius", "0.5"}));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Sequence cli = loadSequence(dir / "a");

  // The same stroke through the document's API, as the workstation and a VR grab make it.
  EditDocument document(std::make_unique<EditSession>(loadSequence(dir / "rod")));
  RigidEffector op;
  op.center = 1;
  op.translation = Eigen::Vector3d(0.02, 0.03, -0.01).cast<float>();
  op.rotation = Eigen::Quaternionf(
      Eigen::AngleAxisf(static_cast<float>(30 * kPi / 180), Eigen::Vector3f::UnitZ()));
  Brush brush;
  brush.falloff.radius = 0.5;
  ASSERT_TRUE(document.beginDrag(document.strokeOf(0, RigidEffector{1, {}, {}}, brush, {})));
  document.updateDrag(op);
  ASSERT_TRUE(document.commitDrag());
  ASSERT_EQ(cli.frameCount(), 4);
  for (int f = 0; f < 4; ++f) {
    EXPECT_TRUE(sameBits(cli.frames[f].vertices, document.session().vertices(f))) << "frame " << f;
    EXPECT_TRUE(sameBits(*cli.frames[f].centers, document.session().centers(f))) << "frame " << f;
  }
  // The grabbed center itself: c + t (its own turn moves it nowhere).
  const Sequence before = loadSequence(dir / "rod");
  const Eigen::Vector3f expected =
      before.frames[0].centers->row(1).transpose() + Eigen::Vector3f(0.02f, 0.03f, -0.01f);
  EXPECT_LT((cli.frames[0].centers->row(1).transpose() - expected).norm(), 1e-6f);
}

TEST(CliEditRigid, RefusesAZeroAxis) {
  test::ScratchDir dir;
  test::writeRodSequence(dir / "rod", 2, true);
  const auto r = runCommand({TVM_CLI, "edit", (dir / "rod").string(), "--rigid", "1", "0", "0", "0",
                             "0", "0", "0", "0", "30", "--out", (dir / "a").string()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_THAT(r.err, ::testing::HasSubstr("--rigid needs a non-zero axis"));
  EXPECT_FALSE(std::filesystem::exists(dir / "a"));
}

}  // namespace
}  // namespace tvm
