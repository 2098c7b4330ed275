// `tvm edit`'s artist operations as a user runs them (issue 16 item 7): a grab, a bone, an
// animated amount and a mirror on the rod; the folder is bit for bit what the edit document
// makes of the same strokes, its edits.json replays to the same bytes, and bad keys are
// refused by name.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "app/rod_sequence.h"
#include "pipeline/edit/edit_document.h"
#include "pipeline/formats/sequence_loader.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

using test::runCommand;

std::vector<std::string> artist(const std::filesystem::path& in, const std::filesystem::path& out) {
  return {TVM_CLI,
          "edit",
          in.string(),
          "--grab",
          "1",
          "0.6",
          "0.05",
          "0.0",
          "0",
          "0.03",
          "0",
          "--bone",
          "2",
          "0.1",
          "0",
          "0",
          "0.1",
          "0",
          "1",
          "20",
          "--bone-centers",
          "2",
          "--amount",
          "0:0",
          "3:1:linear",
          "--mirror-plane",
          "1",
          "0",
          "0",
          "0.55",
          "--radius",
          "0.4",
          "--out",
          out.string(),
          "--quiet"};
}

TEST(CliEditArtist, TheFolderIsTheDocumentsStrokesAndItsLogReplaysToTheSameBytes) {
  test::ScratchDir dir;
  test::writeRodSequence(dir / "rod", 4, true);
  const auto r = runCommand(artist(dir / "rod", dir / "a"));
  ASSERT_EQ(r.exitCode, 0) << r.err;

  // The same strokes through the document, as the workstation will make them.
  EditDocument doc(std::make_unique<EditSession>(loadSequence(dir / "rod")));
  doc.setMirror(MirrorPlane{Eigen::Vector3f::UnitX(), 0.55f});
  Brush brush;
  brush.falloff.radius = 0.4;
  CarrySettings carry;
  carry.amount.keys = {{0, 0.0f, AmountEase::Smooth}, {3, 1.0f, AmountEase::Linear}};
  doc.commit(doc.anchoredStroke(1, Eigen::Vector3f(0.6f, 0.05f, 0.0f),
                                TranslateCenter{0, Eigen::Vector3f(0, 0.03f, 0)}, brush, carry));
  BoneRotate bone;
  bone.from = {0.1f, 0, 0};
  bone.to = {0.1f, 0, 1};
  bone.angle = static_cast<float>(20 * 3.14159265358979323846 / 180);
  bone.centers = {2};
  doc.commit(doc.strokeOf(2, bone, brush, carry));
  const Sequence cli = loadSequence(dir / "a");
  for (int f = 0; f < 4; ++f) {
    EXPECT_TRUE((cli.frames[f].vertices.array() == doc.session().vertices(f).array()).all())
        << "frame " << f;
    EXPECT_TRUE((cli.frames[f].centers->array() == doc.session().centers(f).array()).all())
        << "frame " << f;
  }
  // Frame 0 has amount 0: as it was.
  EXPECT_TRUE(
      (cli.frames[0].vertices.array() == loadSequence(dir / "rod").frames[0].vertices.array())
          .all());

  const auto replay =
      runCommand({TVM_CLI, "edit", (dir / "rod").string(), "--log",
                  (dir / "a" / "edits.json").string(), "--out", (dir / "b").string(), "--quiet"});
  ASSERT_EQ(replay.exitCode, 0) << replay.err;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir / "a")) {
    if (!entry.is_regular_file()) continue;
    const auto relative = std::filesystem::relative(entry.path(), dir / "a");
    EXPECT_EQ(test::fileBytes(entry.path()), test::fileBytes(dir / "b" / relative)) << relative;
  }
}

TEST(CliEditArtist, BadAmountKeysAndBonesWithoutCentersAreRefused) {
  test::ScratchDir dir;
  test::writeRodSequence(dir / "rod", 2, true);
  const std::string rod = (dir / "rod").string(), out = (dir / "a").string();
  auto r = runCommand({TVM_CLI, "edit", rod, "--translate", "0", "0", "0", "0.1", "0", "--amount",
                       "1:x", "--out", out});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_THAT(r.err, ::testing::HasSubstr("--amount key '1:x'"));
  r = runCommand({TVM_CLI, "edit", rod, "--translate", "0", "0", "0", "0.1", "0", "--amount", "3:1",
                  "2:0", "--out", out});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_THAT(r.err, ::testing::HasSubstr("does not come after frame 3"));
  r = runCommand(
      {TVM_CLI, "edit", rod, "--bone", "0", "0", "0", "0", "0", "0", "1", "10", "--out", out});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_THAT(r.err, ::testing::HasSubstr("--bone needs --bone-centers or --bone-far"));
  EXPECT_FALSE(std::filesystem::exists(dir / "a"));
}

}  // namespace
}  // namespace tvm
