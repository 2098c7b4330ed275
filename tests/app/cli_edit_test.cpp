// `tvm edit` as a user runs it: a single operation, then its edit log replayed headless to
// the same bits; bad arguments fail with a message.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <limits>

#include "pipeline/formats/sequence_loader.h"
#include "support/run_command.h"
#include "support/test_paths.h"
#include "support/textured_sequence.h"

namespace tvm {
namespace {

using test::runCommand;
using ::testing::HasSubstr;

TEST(CliEdit, DefaultRadiusIsThreeMeanCenterSpacings) {
  TVM_REQUIRE_SHARED(pent, "pent");
  test::ScratchDir dir;
  const auto r = runCommand({TVM_CLI, "edit", pent.string(), "--translate", "12", "0", "0.1", "0",
                             "0", "--out", (dir / "a").string(), "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // The mean over frames of each center's distance to its nearest other one, by brute force.
  const Sequence seq = loadSequence(pent);
  double spacing = 0;
  for (const Frame& f : seq.frames) {
    const Points& c = *f.centers;
    double sum = 0;
    for (int i = 0; i < c.rows(); ++i) {
      double best = std::numeric_limits<double>::infinity();
      for (int j = 0; j < c.rows(); ++j)
        if (j != i) best = std::min(best, (c.row(i) - c.row(j)).cast<double>().norm());
      sum += best;
    }
    spacing += sum / static_cast<double>(c.rows()) / seq.frameCount();
  }
  std::ifstream in(dir / "a" / "edits.json");
  const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = log.find("\"radius\"");
  ASSERT_NE(at, std::string::npos) << log;
  const double radius = std::stod(log.substr(log.find(':', at) + 1));
  EXPECT_NEAR(radius, 3.0 * spacing, 1e-4 * spacing);
}

TEST(CliEdit, TranslateThenReplayTheLogToTheSameBits) {
  TVM_REQUIRE_SHARED(pent, "pent");
  test::ScratchDir dir;
  const auto a =
      runCommand({TVM_CLI, "edit", pent.string(), "--translate", "12", "0", "0.1", "0.05", "0",
                  "--radius", "0.4", "--carry", "rigid", "--out", (dir / "a").string()});
  ASSERT_EQ(a.exitCode, 0) << a.err;
  ASSERT_TRUE(std::filesystem::exists(dir / "a" / "edits.json"));
  const auto b =
      runCommand({TVM_CLI, "edit", pent.string(), "--log", (dir / "a" / "edits.json").string(),
                  "--out", (dir / "b").string(), "--quiet"});
  ASSERT_EQ(b.exitCode, 0) << b.err;

  const Sequence original = loadSequence(pent);
  const Sequence first = loadSequence(dir / "a");
  const Sequence second = loadSequence(dir / "b");
  ASSERT_EQ(first.frameCount(), 50);
  int changed = 0;
  for (int f = 0; f < 50; ++f) {
    EXPECT_TRUE((first.frames[f].vertices.array() == second.frames[f].vertices.array()).all());
    EXPECT_TRUE((*first.frames[f].centers).cwiseEqual(*second.frames[f].centers).all());
    changed += (first.frames[f].vertices.array() != original.frames[f].vertices.array()).any();
  }
  EXPECT_EQ(changed, 50);  // carried to every frame
  // The effector moved by exactly the translation in the edited frame (float32 centers).
  const Eigen::RowVector3f moved = first.frames[0].centers->row(12);
  const Eigen::RowVector3f expected =
      original.frames[0].centers->row(12) + Eigen::RowVector3f(0.1f, 0.05f, 0.0f);
  EXPECT_LT((moved - expected).norm(), 1e-6f);
}

TEST(CliEdit, RejectsBadArgumentsWithAMessage) {
  TVM_REQUIRE_SHARED(pent, "pent");
  test::ScratchDir dir;
  const auto outOfRange = runCommand({TVM_CLI, "edit", pent.string(), "--translate", "5000", "0",
                                      "1", "0", "0", "--out", (dir / "x").string()});
  EXPECT_EQ(outOfRange.exitCode, 1);
  EXPECT_THAT(outOfRange.err, HasSubstr("center 5000 out of range"));
  const auto nothing = runCommand({TVM_CLI, "edit", pent.string(), "--out", (dir / "y").string()});
  EXPECT_EQ(nothing.exitCode, 1);
  EXPECT_THAT(nothing.err, HasSubstr("nothing to do"));
  EXPECT_FALSE(std::filesystem::exists(dir / "x"));
  const auto carry = runCommand({TVM_CLI, "edit", pent.string(), "--translate", "5", "0", "1", "0",
                                 "0", "--carry", "sideways", "--out", (dir / "z").string()});
  EXPECT_EQ(carry.exitCode, 1);
  EXPECT_THAT(carry.err, HasSubstr("--carry: unknown carry method 'sideways' (expected "
                                   "chained-kabsch or rigid)"));
  EXPECT_FALSE(std::filesystem::exists(dir / "z"));
}

// Scripts written before the methods were named by what they do keep working: "published"
// is the chained Kabsch carry and the linear-distance weights, and the log says so.
TEST(CliEdit, PublishedIsStillAcceptedForTheCarryAndTheSurfaceWeights) {
  TVM_REQUIRE_SHARED(pent, "pent");
  test::ScratchDir dir;
  const auto r = runCommand({TVM_CLI, "edit", pent.string(), "--translate", "12", "0", "0.1", "0",
                             "0", "--radius", "0.4", "--carry", "published", "--surface-weights",
                             "published", "--out", (dir / "a").string(), "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::ifstream in(dir / "a" / "edits.json");
  const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(log, HasSubstr("\"chained-kabsch\""));
  EXPECT_THAT(log, HasSubstr("\"linear-distance\""));
  EXPECT_THAT(log, ::testing::Not(HasSubstr("published")));
}

// A textured capture: the edited copy keeps its material library and texture beside the
// meshes; a texture that is gone is a warning on stderr, not a failed edit.
TEST(CliEdit, ATexturedCaptureKeepsItsMaterialsAndWarnsOfMissingOnes) {
  test::ScratchDir dir;
  const Sequence sequence = test::makeTexturedSequence({.frames = 2});
  test::writeTexturedFolder(sequence, dir / "in", "image bytes");
  const auto edited =
      runCommand({TVM_CLI, "edit", (dir / "in").string(), "--translate", "4", "0", "0", "0", "0.1",
                  "--radius", "0.3", "--out", (dir / "out").string(), "--quiet"});
  ASSERT_EQ(edited.exitCode, 0) << edited.err;
  EXPECT_THAT(edited.err, ::testing::Not(HasSubstr("warning")));
  EXPECT_TRUE(std::filesystem::exists(dir / "out/meshes" / test::kTexturedLibrary));
  EXPECT_TRUE(std::filesystem::exists(dir / "out/meshes" / test::kTexturedImage));
  const Sequence back = loadSequence(dir / "out");
  ASSERT_TRUE(back.frames[1].surface);
  EXPECT_EQ(back.frames[1].surface->texCorners, sequence.frames[1].surface->texCorners);

  std::filesystem::remove(dir / "in/meshes" / test::kTexturedImage);
  const auto missing = runCommand({TVM_CLI, "edit", (dir / "in").string(), "--translate", "4", "0",
                                   "0", "0", "0.1", "--out", (dir / "out2").string(), "--quiet"});
  ASSERT_EQ(missing.exitCode, 0) << missing.err;
  EXPECT_THAT(missing.err, HasSubstr("warning: skin.mtl: texture 'skin.png' not copied"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out2/meshes" / test::kTexturedLibrary));
}

}  // namespace
}  // namespace tvm
