// The published sequences beside the checkout (../shared/data); skipped without them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "pipeline/formats/obj_format.h"
#include "pipeline/formats/sequence_loader.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

namespace fs = std::filesystem;

void expectVertexRange(const Sequence& seq, Eigen::Index lo, Eigen::Index hi) {
  Eigen::Index minV = seq.frames[0].vertices.rows();
  Eigen::Index maxV = minV;
  for (const Frame& f : seq.frames) {
    minV = std::min(minV, f.vertices.rows());
    maxV = std::max(maxV, f.vertices.rows());
  }
  EXPECT_EQ(minV, lo);
  EXPECT_EQ(maxV, hi);
}

TEST(FormatsSharedData, PentHas50FramesWith1000Centers) {
  TVM_REQUIRE_SHARED(pent, "pent");
  const Sequence seq = loadSequence(pent);
  EXPECT_EQ(seq.name, "pent");
  EXPECT_EQ(seq.layout, FolderLayout::Subfolders);
  EXPECT_EQ(seq.centersFormat, CentersFormat::Bin);
  ASSERT_EQ(seq.frameCount(), 50);
  EXPECT_EQ(seq.centersPerFrame(), 1000);
  expectVertexRange(seq, 1702, 1922);
  EXPECT_EQ(seq.frames[0].meshFileName, "mesh_0000.obj");
  EXPECT_EQ(seq.frames[49].meshFileName, "mesh_0049.obj");
  EXPECT_EQ(seq.frames[7].centersFileName, "mesh_000res_1000_007.bin");
}

TEST(FormatsSharedData, PentFirstVertexMatchesTheFileText) {
  TVM_REQUIRE_SHARED(pent, "pent");
  const Sequence seq = loadSequence(pent);
  // An independent reading of the first 'v' line with the standard stream parser.
  std::ifstream in(pent / "meshes" / "mesh_0000.obj");
  std::string line;
  while (std::getline(in, line) && line.rfind("v ", 0) != 0) {
  }
  std::istringstream fields(line.substr(2));
  double x = 0, y = 0, z = 0;
  fields >> x >> y >> z;
  ASSERT_FALSE(fields.fail()) << line;
  EXPECT_EQ(seq.frames[0].vertices(0, 0), static_cast<float>(x));
  EXPECT_EQ(seq.frames[0].vertices(0, 1), static_cast<float>(y));
  EXPECT_EQ(seq.frames[0].vertices(0, 2), static_cast<float>(z));
}

TEST(FormatsSharedData, GearsHas101Frames) {
  TVM_REQUIRE_SHARED(gears, "gears");
  std::vector<std::string> warnings;
  const Sequence seq = loadSequence(gears, {}, &warnings);
  ASSERT_EQ(seq.frameCount(), 101);
  EXPECT_FALSE(seq.hasCenters());
  expectVertexRange(seq, 11890, 12104);
  EXPECT_EQ(seq.fps, 30.0);
}

TEST(FormatsSharedData, PrismFramesFollowTheGroundTruthRotation) {
  TVM_REQUIRE_SHARED(prism, "prism");
  const Sequence seq = loadSequence(prism);
  ASSERT_EQ(seq.frameCount(), 50);
  const Points& base = seq.frames[0].vertices;
  ASSERT_EQ(base.rows(), 10);
  double worst = 0;
  for (int k = 0; k < seq.frameCount(); ++k) {
    const Points& v = seq.frames[k].vertices;
    ASSERT_EQ(v.rows(), 10) << "frame " << k;
    const double theta = k * 2.0 * M_PI / 49.0;
    for (int i = 0; i < 10; ++i) {
      const double x = base(i, 0), y = base(i, 1), z = base(i, 2);
      const Eigen::Vector3d expected(x * std::cos(theta) + z * std::sin(theta), y,
                                     -x * std::sin(theta) + z * std::cos(theta));
      worst = std::max(worst, (v.row(i).cast<double>().transpose() - expected).norm());
    }
  }
  // The files keep 6 decimals: anything beyond that would mean frames out of order.
  EXPECT_LT(worst, 1e-5);
}

TEST(FormatsSharedData, EveryCollisionFrameParses) {
  TVM_REQUIRE_SHARED(collision, "collision");
  const Sequence seq = loadSequence(collision);
  EXPECT_EQ(seq.frameCount(), 60);
  expectVertexRange(seq, 2548, 3000);
}

}  // namespace
}  // namespace tvm
