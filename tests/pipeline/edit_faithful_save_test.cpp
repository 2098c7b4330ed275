// Load → edit → save → reload of a textured, coloured, tracked sequence keeps everything the
// files had: texture coordinates and their corners, groups, materials and smoothing at their
// triangles, mtllib, the comment header, vertex colours and the material files; the moved
// vertices' normals are recomputed (against an area-weighted sum written out here), every
// other corner keeps its normal bit for bit, and frames the edit did not reach are written
// byte for byte as they were read.
#include <gtest/gtest.h>

#include <cstring>

#include "pipeline/edit/edit_document.h"
#include "pipeline/formats/file_bytes.h"
#include "pipeline/formats/sequence_loader.h"
#include "pipeline/formats/sequence_writer.h"
#include "support/test_paths.h"
#include "support/textured_sequence.h"

namespace tvm {
namespace {

namespace fs = std::filesystem;

bool sameBytes(const void* a, const void* b, size_t bytes) {
  return std::memcmp(a, b, bytes) == 0;
}

// The area-weighted normal of vertex v over every triangle around it.
Eigen::Vector3d areaWeighted(const Points& p, const Triangles& t, int v) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (Eigen::Index i = 0; i < t.rows(); ++i) {
    if (t(i, 0) != v && t(i, 1) != v && t(i, 2) != v) continue;
    const Eigen::Vector3d a = p.row(t(i, 0)).cast<double>().transpose();
    const Eigen::Vector3d b = p.row(t(i, 1)).cast<double>().transpose();
    const Eigen::Vector3d c = p.row(t(i, 2)).cast<double>().transpose();
    sum += (b - a).cross(c - a);
  }
  return sum.normalized();
}

void expectSameCarriedAttributes(const SurfaceAttributes& a, const SurfaceAttributes& b) {
  EXPECT_EQ(a.comments, b.comments);
  EXPECT_EQ(a.materialLibraries, b.materialLibraries);
  ASSERT_EQ(a.statements.size(), b.statements.size());
  for (size_t i = 0; i < a.statements.size(); ++i) {
    EXPECT_EQ(a.statements[i].kind, b.statements[i].kind);
    EXPECT_EQ(a.statements[i].first, b.statements[i].first);
    EXPECT_EQ(a.statements[i].value, b.statements[i].value);
  }
  ASSERT_EQ(a.texCoords.rows(), b.texCoords.rows());
  ASSERT_EQ(a.texCoords.cols(), b.texCoords.cols());
  EXPECT_TRUE(sameBytes(a.texCoords.data(), b.texCoords.data(), a.texCoords.size() * 4));
  EXPECT_EQ(a.texCorners, b.texCorners);
  ASSERT_EQ(a.colors.values.rows(), b.colors.values.rows());
  EXPECT_TRUE(
      sameBytes(a.colors.values.data(), b.colors.values.data(), a.colors.values.size() * 4));
}

TEST(EditFaithfulSave, EditSaveAndReloadKeepEverythingTheFilesHad) {
  test::ScratchDir dir;
  const std::string image = "not really a png";
  test::writeTexturedFolder(test::makeTexturedSequence({.frames = 4, .colors = true}), dir / "in",
                            image);
  const Sequence loaded = loadSequence(dir / "in");
  EditDocument document(std::make_unique<EditSession>(loaded), dir / "in");
  // Lift the middle center in frame 0; the window reaches frame 1, not frames 2 and 3.
  Stroke stroke;
  stroke.operation = TranslateCenter{4, Eigen::Vector3f(0, 0, 0.15f)};
  stroke.brush.falloff = Falloff::gaussianRadius(0.35);
  stroke.carry.window = {WindowShape::Linear, 1.5};
  document.commit(stroke);
  document.save(dir / "out");
  EXPECT_TRUE(document.lastSaveWarnings().empty());
  const Sequence saved = loadSequence(dir / "out");

  int movedFrames = 0;
  for (int f = 0; f < loaded.frameCount(); ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    const Frame& before = loaded.frames[f];
    const Frame& after = saved.frames[f];
    ASSERT_TRUE(after.surface);
    expectSameCarriedAttributes(*before.surface, *after.surface);
    const Points current = document.session().vertices(f);
    ASSERT_TRUE(sameBytes(after.vertices.data(), current.data(), current.size() * 4));
    EXPECT_EQ(after.triangles, before.triangles);
    // One normal per vertex in, one per vertex out.
    EXPECT_EQ(after.surface->normalCorners, before.surface->normalCorners);
    int moved = 0;
    for (int v = 0; v < current.rows(); ++v) {
      const bool same = sameBytes(current.row(v).data(), before.vertices.row(v).data(), 12);
      const Eigen::Vector3f n = after.surface->normals.row(v);
      if (same) {
        EXPECT_TRUE(sameBytes(n.data(), before.surface->normals.row(v).data(), 12)) << v;
      } else {
        ++moved;
        EXPECT_LT((n.cast<double>() - areaWeighted(current, after.triangles, v)).norm(), 1e-6) << v;
      }
    }
    const std::string name = "meshes/" + before.meshFileName;
    if (moved == 0) {
      EXPECT_EQ(readFileBytes(dir / "out" / name), readFileBytes(dir / "in" / name));
    } else {
      ++movedFrames;
      EXPECT_NE(readFileBytes(dir / "out" / name), readFileBytes(dir / "in" / name));
    }
  }
  EXPECT_EQ(movedFrames, 2);
  EXPECT_EQ(readFileBytes(dir / "out/meshes/materials/skin.png"), image);
  EXPECT_EQ(readFileBytes(dir / "out/meshes/materials/skin.mtl"),
            readFileBytes(dir / "in/meshes/materials/skin.mtl"));
  // Saving the reloaded copy changes nothing: the attributes came back whole.
  saveSequence(saved, dir / "again", dir / "out");
  for (const Frame& frame : saved.frames)
    EXPECT_EQ(readFileBytes(dir / "again/meshes" / frame.meshFileName),
              readFileBytes(dir / "out/meshes" / frame.meshFileName));
}

TEST(EditFaithfulSave, TheCurrentSequenceSharesTheAttributesOfUneditedFrames) {
  const Sequence sequence = test::makeTexturedSequence({.frames = 3});
  EditSession session(sequence);
  Stroke stroke;
  stroke.operation = TranslateCenter{0, Eigen::Vector3f(0, 0, 0.1f)};
  stroke.brush.falloff = Falloff::gaussianRadius(0.3);
  stroke.carry.window = {WindowShape::Linear, 0.5};  // frame 0 only
  session.commit(stroke);
  const Sequence current = session.currentSequence();
  EXPECT_NE(current.frames[0].surface, sequence.frames[0].surface);  // its normals moved
  EXPECT_EQ(current.frames[1].surface, sequence.frames[1].surface);  // the same object
  EXPECT_EQ(current.frames[2].surface, sequence.frames[2].surface);
}

}  // namespace
}  // namespace tvm
