#include "pipeline/formats/sequence_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <fstream>

#include <ctime>
#include <fstream>
#include <regex>

#include "formats_test_helpers.h"
#include "pipeline/formats/centers_file.h"
#include "pipeline/formats/obj_format.h"
#include "pipeline/formats/sequence_loader.h"
#include "pipeline/formats/settings_xml.h"
#include "pipeline/formats/tracker_transforms.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

namespace fs = std::filesystem;
using test::errorMessage;
using ::testing::HasSubstr;

// A loaded sequence with every optional part: .xyz centers, transforms, fps.
Sequence makeLoadedSequence(const fs::path& seq, int frames = 6) {
  fs::create_directories(seq / "meshes");
  fs::create_directories(seq / "centers");
  for (int f = 0; f < frames; ++f) {
    Mesh mesh = test::awkwardMesh(f + 20);
    writeObj(seq / "meshes" / ("frame" + std::to_string(f) + ".obj"), mesh);
    Points c = mesh.vertices.topRows(3);
    writeCenters(seq / "centers" / ("mesh_000res_3_" + std::to_string(f) + ".xyz"), c);
    std::vector<RigidTransform> t(3);
    t[0].translation = Eigen::Vector3f(0.1f * f, 1.0f / 3.0f, 0);
    writeTrackerTransforms(seq / "centers" / ("mesh_000transform_3_" + std::to_string(f) + ".txt"),
                           t);
  }
  writeSettingsXml(seq / "settings.xml", 12.5);
  return loadSequence(seq);
}

// Files and folders directly in `folder` (hidden ones included).
std::vector<std::string> entries(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(folder))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

void expectSameSequence(const Sequence& a, const Sequence& b) {
  EXPECT_EQ(a.fps, b.fps);
  EXPECT_EQ(a.layout, b.layout);
  EXPECT_EQ(a.centersFormat, b.centersFormat);
  ASSERT_EQ(a.frameCount(), b.frameCount());
  for (int f = 0; f < a.frameCount(); ++f) {
    const Frame& x = a.frames[f];
    const Frame& y = b.frames[f];
    EXPECT_EQ(x.meshFileName, y.meshFileName);
    EXPECT_EQ(x.centersFileName, y.centersFileName);
    EXPECT_EQ(x.transformsFileName, y.transformsFileName);
    EXPECT_TRUE(test::sameBits(x.vertices, y.vertices)) << "frame " << f;
    EXPECT_EQ(x.triangles, y.triangles);
    ASSERT_EQ(x.centers.has_value(), y.centers.has_value());
    if (x.centers) {
      EXPECT_TRUE(test::sameBits(*x.centers, *y.centers));
    }
    ASSERT_EQ(x.centerTransforms.has_value(), y.centerTransforms.has_value());
    if (x.centerTransforms) {
      ASSERT_EQ(x.centerTransforms->size(), y.centerTransforms->size());
      for (size_t i = 0; i < x.centerTransforms->size(); ++i) {
        EXPECT_EQ((*x.centerTransforms)[i].rotation, (*y.centerTransforms)[i].rotation);
        EXPECT_EQ((*x.centerTransforms)[i].translation, (*y.centerTransforms)[i].translation);
      }
    }
  }
}

TEST(FormatsWriter, DefaultFolderIsBesideTheInputWithATimestamp) {
  std::tm tm{};
  tm.tm_year = 2024 - 1900;
  tm.tm_mon = 2;
  tm.tm_mday = 7;
  tm.tm_hour = 9;
  tm.tm_min = 5;
  tm.tm_sec = 3;
  tm.tm_isdst = -1;
  const auto now = std::chrono::system_clock::from_time_t(std::mktime(&tm));
  EXPECT_EQ(defaultSaveFolder("/data/seqs/walk", now), fs::path("/data/seqs/walk_20240307-090503"));
  EXPECT_EQ(defaultSaveFolder("/data/seqs/walk/", now),
            fs::path("/data/seqs/walk_20240307-090503"));
  const std::string name =
      defaultSaveFolder("/x/pent", std::chrono::system_clock::now()).filename().string();
  EXPECT_TRUE(std::regex_match(name, std::regex(R"(pent_\d{8}-\d{6})"))) << name;
}

TEST(FormatsWriter, SaveThenLoadGivesIdenticalData) {
  test::ScratchDir dir;
  const Sequence original = makeLoadedSequence(dir / "in");
  const fs::path out = saveSequence(original, dir / "out", dir / "in");
  EXPECT_EQ(out, dir / "out");
  EXPECT_TRUE(fs::exists(dir / "out" / "meshes" / "frame3.obj"));
  EXPECT_TRUE(fs::exists(dir / "out" / "centers" / "mesh_000res_3_3.xyz"));
  EXPECT_TRUE(fs::exists(dir / "out" / "centers" / "mesh_000transform_3_3.txt"));
  const Sequence back = loadSequence(dir / "out");
  EXPECT_EQ(back.name, "out");
  expectSameSequence(original, back);
}

TEST(FormatsWriter, FlatLayoutAndBinCentersSurvive) {
  test::ScratchDir dir;
  fs::create_directories(dir / "in" / "centers");
  for (int f = 0; f < 3; ++f) {
    writeObj(dir / "in" / ("m" + std::to_string(f) + ".obj"), test::awkwardMesh(f));
    writeCenters(dir / "in" / "centers" / ("c" + std::to_string(f) + ".bin"),
                 test::awkwardMesh(f).vertices);
  }
  const Sequence original = loadSequence(dir / "in");
  ASSERT_EQ(original.layout, FolderLayout::Flat);
  saveSequence(original, dir / "out", dir / "in");
  EXPECT_TRUE(fs::exists(dir / "out" / "m1.obj"));
  EXPECT_TRUE(fs::exists(dir / "out" / "centers" / "c1.bin"));
  expectSameSequence(original, loadSequence(dir / "out"));
}

TEST(FormatsWriter, AtomicSaveLeavesNoTemporaryFolder) {
  test::ScratchDir dir;
  const Sequence seq = makeLoadedSequence(dir / "in");
  saveSequence(seq, dir / "out", dir / "in");
  EXPECT_EQ(entries(dir.path()), (std::vector<std::string>{"in", "out"}));
  EXPECT_EQ(entries(dir / "out"), (std::vector<std::string>{"centers", "meshes", "settings.xml"}));
}

TEST(FormatsWriter, AddedFilesAppearWithTheFramesOrNotAtAll) {
  test::ScratchDir dir;
  const Sequence seq = makeLoadedSequence(dir / "in");
  // Written while the target does not exist yet: inside the temporary folder.
  bool targetExisted = true;
  saveSequence(seq, dir / "out", dir / "in", {}, [&](const fs::path& folder) {
    targetExisted = fs::exists(dir / "out");
    std::ofstream(folder / "edits.json") << "[]\n";
  });
  EXPECT_FALSE(targetExisted);
  EXPECT_EQ(entries(dir / "out"),
            (std::vector<std::string>{"centers", "edits.json", "meshes", "settings.xml"}));
  // A failure while adding files leaves no folder at all.
  EXPECT_THAT(errorMessage([&] {
                saveSequence(seq, dir / "out2", dir / "in", {}, [](const fs::path& folder) {
                  throw Error((folder / "edits.json").string() + ": cannot write");
                });
              }),
              HasSubstr("cannot write"));
  EXPECT_EQ(entries(dir.path()), (std::vector<std::string>{"in", "out"}));
}

TEST(FormatsWriter, RefusesTheInputFolder) {
  test::ScratchDir dir;
  const Sequence seq = makeLoadedSequence(dir / "in");
  const std::string msg = errorMessage([&] { saveSequence(seq, dir / "in", dir / "in"); });
  EXPECT_THAT(msg, HasSubstr((dir / "in").string()));
  EXPECT_THAT(msg, HasSubstr("is the input folder"));
  EXPECT_EQ(entries(dir.path()), (std::vector<std::string>{"in"}));
}

TEST(FormatsWriter, RefusesAFolderInsideTheInput) {
  test::ScratchDir dir;
  const Sequence seq = makeLoadedSequence(dir / "in");
  const std::string msg =
      errorMessage([&] { saveSequence(seq, dir / "in" / "sub" / ".." / "copy", dir / "in"); });
  EXPECT_THAT(msg, HasSubstr("inside"));
  EXPECT_FALSE(fs::exists(dir / "in" / "copy"));
  // Also through a different spelling of the input path.
  const std::string msg2 =
      errorMessage([&] { saveSequence(seq, dir / "in" / "copy", dir / "in" / "meshes" / ".."); });
  EXPECT_THAT(msg2, HasSubstr("input folder"));
}

TEST(FormatsWriter, RefusesAnExistingTarget) {
  test::ScratchDir dir;
  const Sequence seq = makeLoadedSequence(dir / "in");
  fs::create_directories(dir / "taken");
  const std::string msg = errorMessage([&] { saveSequence(seq, dir / "taken", {}); });
  EXPECT_THAT(msg, HasSubstr("taken"));
  EXPECT_THAT(msg, HasSubstr("already exists"));
  EXPECT_TRUE(fs::is_empty(dir / "taken"));
}

TEST(FormatsWriter, MissingParentFolder) {
  test::ScratchDir dir;
  const Sequence seq = makeLoadedSequence(dir / "in");
  const std::string msg = errorMessage([&] { saveSequence(seq, dir / "no" / "out", {}); });
  EXPECT_THAT(msg, HasSubstr((dir / "no").string()));
  EXPECT_THAT(msg, HasSubstr("folder not found"));
}

TEST(FormatsWriter, CancelLeavesNothing) {
  test::ScratchDir dir;
  const Sequence seq = makeLoadedSequence(dir / "in", 20);
  int calls = 0;
  EXPECT_THROW(saveSequence(seq, dir / "out", dir / "in",
                            [&](double, std::string_view) { return ++calls < 3; }),
               Cancelled);
  EXPECT_EQ(entries(dir.path()), (std::vector<std::string>{"in"}));
}

TEST(FormatsWriter, FailureLeavesNothing) {
  test::ScratchDir dir;
  Sequence seq = makeLoadedSequence(dir / "in");
  seq.frames[4].centersFileName = "c.unknown";  // an unwritable name is found before writing
  EXPECT_THAT(errorMessage([&] { saveSequence(seq, dir / "out", dir / "in"); }),
              HasSubstr("frame 4"));
  seq = makeLoadedSequence(dir / "in2");
  seq.frames[3].vertices(0, 0) = std::numeric_limits<float>::quiet_NaN();
  seq.frames[3].triangles(0, 0) = 99;  // out of range: validate() refuses before writing
  EXPECT_THAT(errorMessage([&] { saveSequence(seq, dir / "out", {}); }), HasSubstr("frame 3"));
  EXPECT_EQ(entries(dir.path()), (std::vector<std::string>{"in", "in2"}));
}

TEST(FormatsWriter, DefaultNamesForAFreshSequence) {
  test::ScratchDir dir;
  Sequence seq;
  seq.name = "fresh";
  seq.centersFormat = CentersFormat::Bin;
  for (int f = 0; f < 3; ++f) {
    Frame frame;
    const Mesh m = test::awkwardMesh(f);
    frame.vertices = m.vertices;
    frame.triangles = m.triangles;
    frame.centers = m.vertices.topRows(2);
    seq.frames.push_back(frame);
  }
  saveSequence(seq, dir / "fresh", {});
  EXPECT_TRUE(fs::exists(dir / "fresh" / "meshes" / "mesh_0002.obj"));
  EXPECT_TRUE(fs::exists(dir / "fresh" / "centers" / "mesh_0002.bin"));
  const Sequence back = loadSequence(dir / "fresh");
  EXPECT_EQ(back.centersPerFrame(), 2);
  EXPECT_TRUE(test::sameBits(back.frames[1].vertices, seq.frames[1].vertices));
}

// Issue 17 item 7: file names a sequence carries (read from a folder, or handed in by other
// code) cannot make a save write outside its folder: anything but a plain file name is
// refused before the first byte is written, naming the frame and the name.
TEST(FormatsWriter, NamesThatWouldLeaveTheFolderAreRefused) {
  test::ScratchDir dir;
  const fs::path outside = dir / "outside.obj";
  struct Case {
    const char* what;
    std::string Frame::*field;
    std::string name;
  };
  const std::vector<Case> cases = {
      {"mesh", &Frame::meshFileName, "../outside.obj"},
      {"mesh", &Frame::meshFileName, outside.string()},  // absolute
      {"mesh", &Frame::meshFileName, "sub/inner.obj"},
      {"mesh", &Frame::meshFileName, ".."},
      {"centers", &Frame::centersFileName, "../outside.bin"},
      {"centers", &Frame::centersFileName, "/tmp/outside.bin"},
      {"transforms", &Frame::transformsFileName, "../../transform_2_0.txt"},
      {"transforms", &Frame::transformsFileName, "centers/../../transform_2_0.txt"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    Sequence seq;
    seq.centersFormat = CentersFormat::Bin;
    for (int f = 0; f < 2; ++f) {
      Frame frame;
      const Mesh m = test::awkwardMesh(f);
      frame.vertices = m.vertices;
      frame.triangles = m.triangles;
      frame.centers = m.vertices.topRows(2);
      frame.centerTransforms.emplace(2);
      seq.frames.push_back(frame);
    }
    seq.frames[1].*c.field = c.name;
    const std::string message = errorMessage([&] { saveSequence(seq, dir / "out", {}); });
    EXPECT_THAT(message, HasSubstr("frame 1"));
    EXPECT_THAT(message, HasSubstr(std::string(c.what) + " file name '" + c.name + "'"));
    EXPECT_THAT(message, HasSubstr("not a plain file name"));
    EXPECT_FALSE(fs::exists(dir / "out"));
    EXPECT_FALSE(fs::exists(outside));
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{});  // no temporary left either
  }
}

}  // namespace
}  // namespace tvm
