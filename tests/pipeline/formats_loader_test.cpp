#include "pipeline/formats/sequence_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include <Eigen/Geometry>
#include <iomanip>
#include <sstream>
#include <thread>

#include "formats_test_helpers.h"
#include "pipeline/formats/centers_file.h"
#include "pipeline/formats/file_bytes.h"
#include "pipeline/formats/obj_format.h"
#include "pipeline/formats/ply_format.h"
#include "pipeline/formats/sequence_writer.h"
#include "pipeline/formats/settings_xml.h"
#include "pipeline/formats/tracker_transforms.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

namespace fs = std::filesystem;
using test::errorMessage;
using ::testing::HasSubstr;

Mesh frameMesh(int f) {
  Mesh mesh = test::awkwardMesh(100 + f);
  mesh.vertices.array() += static_cast<float>(f);  // frame f's vertices start at about f
  return mesh;
}

Points frameCenters(int f, int k = 4) {
  Points c(k, 3);
  for (int i = 0; i < k; ++i)
    c.row(i) = Eigen::RowVector3f(f, i, 0.5f);
  return c;
}

// A published-layout sequence: meshes/mesh_<f>.obj (unpadded, so natural order matters),
// centers in the reference tracker's naming when `centersExt` is given.
void makeSequence(const fs::path& seq, int frames, const std::string& centersExt = "", int k = 4) {
  fs::create_directories(seq / "meshes");
  for (int f = 0; f < frames; ++f) {
    writeObj(seq / "meshes" / ("mesh_" + std::to_string(f) + ".obj"), frameMesh(f));
    if (!centersExt.empty()) {
      fs::create_directories(seq / "centers");
      writeCenters(seq / "centers" /
                       ("mesh_000res_" + std::to_string(k) + "_" + std::to_string(f) + centersExt),
                   frameCenters(f, k));
    }
  }
}

TEST(FormatsLoader, PublishedLayoutInNaturalOrder) {
  test::ScratchDir dir;
  makeSequence(dir / "walk", 12, ".bin");
  writeSettingsXml(dir / "walk" / "settings.xml", 25.0);
  std::vector<std::string> warnings;
  const Sequence seq = loadSequence(dir / "walk", {}, &warnings);
  EXPECT_EQ(seq.name, "walk");
  EXPECT_EQ(seq.layout, FolderLayout::Subfolders);
  EXPECT_EQ(seq.centersFormat, CentersFormat::Bin);
  EXPECT_EQ(seq.fps, 25.0);
  EXPECT_TRUE(warnings.empty());
  ASSERT_EQ(seq.frameCount(), 12);
  ASSERT_EQ(seq.centersPerFrame(), 4);
  for (int f = 0; f < 12; ++f) {
    const Frame& frame = seq.frames[f];
    EXPECT_EQ(frame.meshFileName, "mesh_" + std::to_string(f) + ".obj");
    EXPECT_EQ(frame.centersFileName, "mesh_000res_4_" + std::to_string(f) + ".bin");
    EXPECT_TRUE(test::sameBits(frame.vertices, frameMesh(f).vertices)) << "frame " << f;
    EXPECT_EQ((*frame.centers)(0, 0), static_cast<float>(f));
  }
}

TEST(FormatsLoader, XyzCentersAndTransforms) {
  test::ScratchDir dir;
  makeSequence(dir / "s", 3, ".xyz", 2);
  for (int f = 0; f < 3; ++f) {
    std::vector<RigidTransform> t(2);
    t[1].translation = Eigen::Vector3f(f, 0, 0);
    writeTrackerTransforms(
        dir / "s" / "centers" / ("mesh_000transform_2_" + std::to_string(f) + ".txt"), t);
  }
  const Sequence seq = loadSequence(dir / "s");
  EXPECT_EQ(seq.centersFormat, CentersFormat::Xyz);
  ASSERT_TRUE(seq.frames[2].centerTransforms);
  EXPECT_EQ(seq.frames[2].transformsFileName, "mesh_000transform_2_2.txt");
  EXPECT_EQ((*seq.frames[2].centerTransforms)[1].translation.x(), 2.0f);
}

TEST(FormatsLoader, FlatLayoutWithMixedMeshFormats) {
  test::ScratchDir dir;
  writeObj(dir / "f_1.obj", frameMesh(1));
  writePly(dir / "f_2.PLY", frameMesh(2));
  writeObj(dir / "f_10.obj", frameMesh(10));
  test::writeText(dir / "notes.txt", "not a frame");
  std::vector<std::string> warnings;
  const Sequence seq = loadSequence(dir.path(), {}, &warnings);
  EXPECT_EQ(seq.layout, FolderLayout::Flat);
  EXPECT_EQ(seq.centersFormat, CentersFormat::None);
  EXPECT_FALSE(seq.hasCenters());
  ASSERT_EQ(seq.frameCount(), 3);
  EXPECT_EQ(seq.frames[0].meshFileName, "f_1.obj");
  EXPECT_EQ(seq.frames[1].meshFileName, "f_2.PLY");
  EXPECT_EQ(seq.frames[2].meshFileName, "f_10.obj");
  EXPECT_EQ(seq.fps, 30.0);
}

TEST(FormatsLoader, ProgressComesFromTheCallingThreadAndEndsAtOne) {
  test::ScratchDir dir;
  makeSequence(dir / "s", 20, ".bin");
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<double> fractions;
  bool otherThread = false;
  loadSequence(dir / "s", [&](double fraction, std::string_view) {
    otherThread |= std::this_thread::get_id() != caller;
    fractions.push_back(fraction);
    return true;
  });
  EXPECT_FALSE(otherThread);
  ASSERT_GE(fractions.size(), 2u);
  EXPECT_EQ(fractions.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
}

TEST(FormatsLoader, CancelThrowsCancelled) {
  test::ScratchDir dir;
  makeSequence(dir / "s", 20);
  int calls = 0;
  EXPECT_THROW(loadSequence(dir / "s", [&](double, std::string_view) { return ++calls < 3; }),
               Cancelled);
}

TEST(FormatsLoader, MissingFolder) {
  test::ScratchDir dir;
  const std::string msg = errorMessage([&] { loadSequence(dir / "nope"); });
  EXPECT_THAT(msg, HasSubstr((dir / "nope").string()));
  EXPECT_THAT(msg, HasSubstr("folder not found"));
}

TEST(FormatsLoader, FolderWithoutMeshFiles) {
  test::ScratchDir dir;
  fs::create_directories(dir / "s" / "meshes");
  test::writeText(dir / "s" / "meshes" / "readme.txt", "x");
  const std::string msg = errorMessage([&] { loadSequence(dir / "s"); });
  EXPECT_THAT(msg, HasSubstr((dir / "s" / "meshes").string()));
  EXPECT_THAT(msg, HasSubstr("no mesh files (expected *.obj, *.ply or *.off"));
}

TEST(FormatsLoader, CentersCountDifferingFromFrameZero) {
  test::ScratchDir dir;
  makeSequence(dir / "s", 5, ".bin");
  writeCenters(dir / "s" / "centers" / "mesh_000res_4_3.bin", frameCenters(3, 5));
  const std::string msg = errorMessage([&] { loadSequence(dir / "s"); });
  EXPECT_THAT(msg, HasSubstr("frame 3"));
  EXPECT_THAT(msg, HasSubstr("mesh_000res_4_3.bin has 5 centers, expected 4 as in frame 0"));
  EXPECT_THAT(msg, HasSubstr("mesh_000res_4_0.bin"));
}

TEST(FormatsLoader, FewerCentersFilesThanMeshFiles) {
  test::ScratchDir dir;
  makeSequence(dir / "s", 5, ".bin");
  fs::remove(dir / "s" / "centers" / "mesh_000res_4_2.bin");
  const std::string msg = errorMessage([&] { loadSequence(dir / "s"); });
  EXPECT_THAT(msg, HasSubstr("centers"));
  EXPECT_THAT(msg, HasSubstr("4 centers files for 5 mesh files"));
}

// Found by fuzz_tracking_json: the loader's look at tracking.json (an interrupted run?)
// read its fields with json's value(), which threw nlohmann's type_error past loadSequence
// for a field of another type; tvm info aborted. Now such a file says nothing about a run.
TEST(FormatsLoader, ATrackingJsonWithFieldsOfOtherTypesIsNoInterruptedRun) {
  for (const char* json : {R"({"complete": 1})", R"({"complete": false, "frames_done": "x",
                           "input": 5})",
                           R"([1, 2])", R"({"complete": null})"}) {
    SCOPED_TRACE(json);
    test::ScratchDir dir;
    makeSequence(dir / "s", 5, ".bin");
    fs::remove(dir / "s" / "centers" / "mesh_000res_4_2.bin");
    std::ofstream(dir / "s" / "tracking.json") << json;
    const std::string msg = errorMessage([&] { loadSequence(dir / "s"); });
    if (std::string(json).find("false") != std::string::npos) {
      EXPECT_THAT(msg, HasSubstr("an incomplete `tvm track` run (? of 5 frames tracked"));
      EXPECT_THAT(msg, HasSubstr("tvm track <sequence> --resume"));
    } else {
      EXPECT_THAT(msg, HasSubstr("4 centers files for 5 mesh files"));
    }
  }
}

TEST(FormatsLoader, MoreCentersFilesThanMeshFiles) {
  test::ScratchDir dir;
  makeSequence(dir / "s", 5, ".bin");
  writeCenters(dir / "s" / "centers" / "mesh_000res_4_5.bin", frameCenters(5));
  const std::string msg = errorMessage([&] { loadSequence(dir / "s"); });
  EXPECT_THAT(msg, HasSubstr("6 centers files for 5 mesh files"));
}

TEST(FormatsLoader, MixedBinAndXyz) {
  test::ScratchDir dir;
  makeSequence(dir / "s", 4, ".bin");
  fs::remove(dir / "s" / "centers" / "mesh_000res_4_1.bin");
  writeCenters(dir / "s" / "centers" / "mesh_000res_4_1.xyz", frameCenters(1));
  const std::string msg = errorMessage([&] { loadSequence(dir / "s"); });
  EXPECT_THAT(msg, HasSubstr("both .bin and .xyz"));
  EXPECT_THAT(msg, HasSubstr("3 .bin, 1 .xyz"));
}

TEST(FormatsLoader, TruncatedBinNamesFrameFileAndBytes) {
  test::ScratchDir dir;
  makeSequence(dir / "s", 4, ".bin");
  const fs::path file = dir / "s" / "centers" / "mesh_000res_4_2.bin";
  fs::resize_file(file, fs::file_size(file) - 12);
  const std::string msg = errorMessage([&] { loadSequence(dir / "s"); });
  EXPECT_THAT(msg, HasSubstr("frame 2"));
  EXPECT_THAT(msg, HasSubstr(file.string()));
  EXPECT_THAT(msg, HasSubstr("header says 4 centers, expected 52 bytes"));
  EXPECT_THAT(msg, HasSubstr("found 40"));
}

TEST(FormatsLoader, EmptyMeshNamesTheFrame) {
  test::ScratchDir dir;
  makeSequence(dir / "s", 4);
  test::writeText(dir / "s" / "meshes" / "mesh_1.obj", "# nothing\n");
  const std::string msg = errorMessage([&] { loadSequence(dir / "s"); });
  EXPECT_THAT(msg, HasSubstr("frame 1"));
  EXPECT_THAT(msg, HasSubstr("mesh_1.obj"));
  EXPECT_THAT(msg, HasSubstr("empty mesh"));
}

TEST(FormatsLoader, MalformedLineNamesFrameFileAndLine) {
  test::ScratchDir dir;
  makeSequence(dir / "s", 4);
  test::writeText(dir / "s" / "meshes" / "mesh_2.obj", "v 0 0 0\nv 1 0 0\nv 0 1 oops\nf 1 2 3\n");
  const std::string msg = errorMessage([&] { loadSequence(dir / "s"); });
  EXPECT_THAT(msg, HasSubstr("frame 2"));
  EXPECT_THAT(msg, HasSubstr("mesh_2.obj:3"));
  EXPECT_THAT(msg, HasSubstr("malformed number 'oops'"));
}

TEST(FormatsLoader, NanCenterNamesFrameAndLine) {
  test::ScratchDir dir;
  makeSequence(dir / "s", 3, ".xyz");
  test::writeText(dir / "s" / "centers" / "mesh_000res_4_1.xyz", "0 0 0\n1 1 1\n2 nan 2\n3 3 3\n");
  const std::string msg = errorMessage([&] { loadSequence(dir / "s"); });
  EXPECT_THAT(msg, HasSubstr("frame 1"));
  EXPECT_THAT(msg, HasSubstr("mesh_000res_4_1.xyz:3"));
  EXPECT_THAT(msg, HasSubstr("not finite"));
}

TEST(FormatsLoader, SeveralBadFramesReportTheFirstInFrameOrder) {
  test::ScratchDir dir;
  makeSequence(dir / "s", 30);
  for (int f : {29, 17, 9, 22})
    test::writeText(dir / "s" / "meshes" / ("mesh_" + std::to_string(f) + ".obj"), "v 1 2\n");
  for (int run = 0; run < 5; ++run)
    EXPECT_THAT(errorMessage([&] { loadSequence(dir / "s"); }), HasSubstr("frame 9: "));
}

TEST(FormatsLoader, TransformsCountMustMatchFrames) {
  test::ScratchDir dir;
  makeSequence(dir / "s", 3, ".bin", 2);
  writeTrackerTransforms(dir / "s" / "centers" / "mesh_000transform_2_0.txt",
                         std::vector<RigidTransform>(2));
  const std::string msg = errorMessage([&] { loadSequence(dir / "s"); });
  EXPECT_THAT(msg, HasSubstr("1 transform files for 3 mesh files"));
}

// A folder as the reference tracker leaves it: meshes, `<prefix>res_<K>_<i>.xyz` centers for
// every frame and `<prefix>transform_<K>_<i>.txt` for frames 1 … N − 1 only, written here as
// text by hand (rotation rows on three lines, the translation on a fourth, ';'-separated).
struct ReferenceFolder {
  static constexpr int kFrames = 5, kCenters = 3;
  fs::path folder;
  std::vector<std::vector<RigidTransform>> written;  // [frame][center], frame 0 unused

  static RigidTransform motion(int f, int c) {
    RigidTransform t;
    t.rotation =
        Eigen::AngleAxisf(0.1f * f + 0.01f * c, Eigen::Vector3f(0.3f, 1, 0.2f).normalized())
            .toRotationMatrix();
    t.translation = Eigen::Vector3f(0.125f * f, -0.5f * c, 1.0f / 3.0f);
    return t;
  }

  static std::string padded(int i) {
    std::string s = std::to_string(i);
    return std::string(3 - s.size(), '0') + s;
  }

  explicit ReferenceFolder(const fs::path& at) : folder(at), written(kFrames) {
    const std::string k = std::to_string(kCenters);
    fs::create_directories(folder / "meshes");
    for (int f = 0; f < kFrames; ++f) {
      writeObj(folder / "meshes" / ("mesh_000" + std::to_string(f) + ".obj"), frameMesh(f));
      std::ostringstream centers;
      for (int c = 0; c < kCenters; ++c)
        centers << f << " " << c << " 0.5\n";
      test::writeText(folder / "centers" / ("mesh_000res_" + k + "_" + padded(f) + ".xyz"),
                      centers.str());
      if (f == 0) continue;
      std::ostringstream text;
      text << std::setprecision(9);
      for (int c = 0; c < kCenters; ++c) {
        const RigidTransform t = motion(f, c);
        written[f].push_back(t);
        for (int r = 0; r < 3; ++r)
          text << t.rotation(r, 0) << ";" << t.rotation(r, 1) << ";" << t.rotation(r, 2) << "\n";
        text << t.translation.x() << ";" << t.translation.y() << ";" << t.translation.z() << "\n";
      }
      test::writeText(transformFile(f), text.str());
    }
  }

  fs::path transformFile(int f) const {
    return folder / "centers" /
           ("mesh_000transform_" + std::to_string(kCenters) + "_" + padded(f) + ".txt");
  }
};

TEST(FormatsLoader, ReferenceTrackerOutputWithoutTheFirstFramesTransforms) {
  test::ScratchDir dir;
  const ReferenceFolder ref(dir / "ref5tf");
  std::vector<std::string> warnings;
  const Sequence seq = loadSequence(ref.folder, {}, &warnings);
  ASSERT_EQ(seq.frameCount(), ReferenceFolder::kFrames);
  ASSERT_EQ(seq.centersPerFrame(), ReferenceFolder::kCenters);
  const Frame& first = seq.frames[0];
  ASSERT_TRUE(first.centerTransforms);
  ASSERT_EQ(first.centerTransforms->size(), size_t(ReferenceFolder::kCenters));
  for (const RigidTransform& t : *first.centerTransforms) {
    EXPECT_EQ(t.rotation, Eigen::Matrix3f::Identity());
    EXPECT_EQ(t.translation, Eigen::Vector3f::Zero());
  }
  // Named as the tracker names the others, though not on disk, so a save is consistent.
  EXPECT_EQ(first.transformsFileName, "mesh_000transform_3_000.txt");
  EXPECT_FALSE(fs::exists(ref.folder / "centers" / first.transformsFileName));
  for (int f = 1; f < ReferenceFolder::kFrames; ++f) {
    const Frame& frame = seq.frames[f];
    ASSERT_TRUE(frame.centerTransforms) << "frame " << f;
    EXPECT_EQ(frame.transformsFileName, ref.transformFile(f).filename().string());
    for (int c = 0; c < ReferenceFolder::kCenters; ++c) {
      EXPECT_EQ((*frame.centerTransforms)[c].rotation, ref.written[f][c].rotation) << f << c;
      EXPECT_EQ((*frame.centerTransforms)[c].translation, ref.written[f][c].translation);
    }
  }
  // The published layout without settings.xml warns about the frame rate too.
  ASSERT_EQ(warnings.size(), 2u);
  const std::string warning =
      warnings[0].find("transform") != std::string::npos ? warnings[0] : warnings[1];
  EXPECT_THAT(warning, HasSubstr("centers"));
  EXPECT_THAT(warning, HasSubstr("no transform file for frame 0"));
  EXPECT_THAT(warning, HasSubstr("identity"));

  // A save writes all five, one naming, and loads back without the warning.
  const fs::path saved = saveSequence(seq, dir / "saved", ref.folder);
  EXPECT_TRUE(fs::exists(saved / "centers" / "mesh_000transform_3_000.txt"));
  std::vector<std::string> again;
  const Sequence back = loadSequence(saved, {}, &again);
  EXPECT_TRUE(again.empty()) << again.front();
  EXPECT_EQ((*back.frames[0].centerTransforms)[2].rotation, Eigen::Matrix3f::Identity());
  EXPECT_EQ((*back.frames[4].centerTransforms)[2].translation, ref.written[4][2].translation);
}

TEST(FormatsLoader, AMissingMiddleTransformIsStillAnError) {
  test::ScratchDir dir;
  const ReferenceFolder ref(dir / "ref");
  fs::remove(ref.transformFile(2));
  std::string msg = errorMessage([&] { loadSequence(ref.folder); });
  EXPECT_THAT(msg, HasSubstr((ref.folder / "centers").string()));
  EXPECT_THAT(msg, HasSubstr("3 transform files for 5 mesh files"));
  // One fewer than the frames, but frame 2's is the missing one, not frame 0's.
  test::writeText(ref.folder / "centers" / "mesh_000transform_3_000.txt",
                  "1 0 0 0 1 0 0 0 1 0 0 0\n1 0 0 0 1 0 0 0 1 0 0 0\n1 0 0 0 1 0 0 0 1 0 0 0\n");
  msg = errorMessage([&] { loadSequence(ref.folder); });
  EXPECT_THAT(msg, HasSubstr((ref.folder / "centers").string()));
  EXPECT_THAT(msg, HasSubstr("4 transform files for 5 mesh files"));
  EXPECT_THAT(msg, HasSubstr("none numbered 2"));
}

TEST(FormatsLoader, MissingSettingsIsAWarningNotAnError) {
  test::ScratchDir dir;
  makeSequence(dir / "s", 2);
  std::vector<std::string> warnings;
  const Sequence seq = loadSequence(dir / "s", {}, &warnings);
  EXPECT_EQ(seq.fps, 30.0);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr("settings.xml"));
}

TEST(FormatsLoader, BoundaryAndNonManifoldMeshesLoad) {
  test::ScratchDir dir;
  // One open triangle fan (boundary) and a frame with an edge shared by three triangles.
  test::writeText(dir / "m_0.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  test::writeText(dir / "m_1.obj",
                  "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 2 5\n");
  EXPECT_EQ(loadSequence(dir.path()).frameCount(), 2);
}

}  // namespace
}  // namespace tvm
