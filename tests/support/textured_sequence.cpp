#include "support/textured_sequence.h"

#include "pipeline/formats/centers_file.h"
#include "pipeline/formats/file_bytes.h"
#include "pipeline/formats/obj_format.h"
#include "pipeline/formats/settings_xml.h"

namespace tvm::test {

namespace fs = std::filesystem;

namespace {

std::string number(int f) {
  std::string digits = std::to_string(f);
  return std::string(4 - std::min<size_t>(4, digits.size()), '0') + digits;
}

// The grid's attributes: the same in every frame (the texture moves with the surface).
std::shared_ptr<SurfaceAttributes> gridAttributes(const TexturedSequenceOptions& o,
                                                  const Triangles& triangles, int leftTriangles) {
  const int n = o.cells, side = n + 1, half = n / 2;
  auto a = std::make_shared<SurfaceAttributes>();
  a->comments = {" textured grid made by the tests", " second header line"};
  a->materialLibraries = {kTexturedLibrary};
  using Kind = FaceStatement::Kind;
  a->statements = {{Kind::Group, 0, "left"},
                   {Kind::Material, 0, kTexturedMaterial},
                   {Kind::Smoothing, 0, "1"},
                   {Kind::Group, leftTriangles, "right"}};
  // Left columns 0 … half map to v in [0, 0.5], right columns half … n to [0.5, 1].
  const int leftCount = (half + 1) * side;
  a->texCoords.resize(leftCount + (n - half + 1) * side, 2);
  auto leftIndex = [&](int i, int j) { return j * (half + 1) + i; };
  auto rightIndex = [&](int i, int j) { return leftCount + j * (n - half + 1) + (i - half); };
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      const float u = float(i) / n, v = float(j) / n;
      if (i <= half) a->texCoords.row(leftIndex(i, j)) << u, 0.5f * v;
      if (i >= half) a->texCoords.row(rightIndex(i, j)) << u, 0.5f + 0.5f * v;
    }
  a->texCorners.resize(triangles.rows(), 3);
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int vertex = triangles(t, k), i = vertex % side, j = vertex / side;
      a->texCorners(t, k) = t < leftTriangles ? leftIndex(i, j) : rightIndex(i, j);
    }
  a->normals = Points::Zero(side * side, 3);
  a->normals.col(2).setOnes();
  a->normalCorners = triangles;
  if (o.colors) {
    a->colors.type = VertexColors::Type::Float32;
    a->colors.values.resize(side * side, 3);
    for (int v = 0; v < side * side; ++v)
      a->colors.values.row(v) << float(v % side) / n, float(v / side) / n, 0.25f;
  }
  return a;
}

}  // namespace

Sequence makeTexturedSequence(const TexturedSequenceOptions& o) {
  const int n = o.cells, side = n + 1, half = n / 2;
  Triangles triangles(2 * n * n, 3);
  int t = 0;
  // The left half's faces first, then the right half's: one group each.
  for (bool left : {true, false})
    for (int j = 0; j < n; ++j)
      for (int i = left ? 0 : half; i < (left ? half : n); ++i) {
        const int a = j * side + i, b = a + 1, c = a + side + 1, d = a + side;
        triangles.row(t++) << a, b, c;
        triangles.row(t++) << a, c, d;
      }
  const std::shared_ptr<const SurfaceAttributes> attributes =
      gridAttributes(o, triangles, 2 * n * half);

  Sequence sequence;
  sequence.name = "textured";
  sequence.fps = 25.0;
  sequence.centersFormat = o.centersPerSide > 0 ? CentersFormat::Xyz : CentersFormat::None;
  for (int f = 0; f < o.frames; ++f) {
    Frame frame;
    frame.vertices.resize(side * side, 3);
    for (int v = 0; v < side * side; ++v)
      frame.vertices.row(v) << float(v % side) / n + f * o.step, float(v / side) / n, 0.0f;
    frame.triangles = triangles;
    frame.surface = attributes;
    frame.meshFileName = "frame_" + number(f) + ".obj";
    const int k = o.centersPerSide;
    if (k > 0) {
      Points centers(k * k, 3);
      for (int c = 0; c < k * k; ++c)
        centers.row(c) << 0.1f + 0.8f * (c % k) / std::max(1, k - 1) + f * o.step,
            0.1f + 0.8f * (c / k) / std::max(1, k - 1), 0.0f;
      frame.centers = centers;
      frame.centersFileName = "frame_" + number(f) + ".xyz";
    }
    sequence.frames.push_back(std::move(frame));
  }
  return sequence;
}

void writeTexturedFolder(const Sequence& sequence, const fs::path& folder,
                         std::string_view imageBytes) {
  const fs::path meshes = folder / "meshes";
  fs::create_directories(meshes / fs::path(kTexturedLibrary).parent_path());
  for (const Frame& frame : sequence.frames) {
    writeObj(meshes / frame.meshFileName, frame.vertices, frame.triangles, frame.surface.get());
    if (frame.centers) {
      fs::create_directories(folder / "centers");
      writeCenters(folder / "centers" / frame.centersFileName, *frame.centers);
    }
  }
  writeFileBytes(meshes / kTexturedLibrary,
                 std::string("# the tests' material\nnewmtl ") + kTexturedMaterial +
                     "\nKa 1 1 1\nKd 1 1 1\nmap_Kd -s 1 1 1 " +
                     fs::path(kTexturedImage).filename().string() + "\n");
  writeFileBytes(meshes / kTexturedImage, imageBytes);
  writeSettingsXml(folder / "settings.xml", sequence.fps);
}

}  // namespace tvm::test
