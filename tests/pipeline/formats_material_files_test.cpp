// A save copies the material libraries and textures its frames name beside the meshes, byte
// for byte and inside the atomic save; what it cannot copy (missing, absolute, `..`, a name
// the save's own files take, a frame made in memory) is a warning and the save goes on; a
// cancel while copying leaves nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "formats_test_helpers.h"
#include "pipeline/formats/file_bytes.h"
#include "pipeline/formats/material_files.h"
#include "pipeline/formats/sequence_loader.h"
#include "pipeline/formats/sequence_writer.h"
#include "support/test_paths.h"
#include "support/textured_sequence.h"

namespace tvm {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kImage = std::string("\x89PNG\r\n\x1a\n\0fake image", 20);

// Every regular file below `folder`, relative, sorted.
std::vector<std::string> filesBelow(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    if (e.is_regular_file()) names.push_back(fs::relative(e.path(), folder).string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(FormatsMaterialFiles, ASaveCopiesTheLibraryAndItsTextureBesideTheMeshes) {
  test::ScratchDir dir;
  test::writeTexturedFolder(test::makeTexturedSequence({}), dir / "in", kImage);
  const Sequence loaded = loadSequence(dir / "in");
  std::vector<std::string> warnings;
  saveSequence(loaded, dir / "out", dir / "in", {}, {}, &warnings);
  EXPECT_THAT(warnings, ::testing::IsEmpty());
  EXPECT_EQ(filesBelow(dir / "out"), filesBelow(dir / "in"));
  EXPECT_EQ(readFileBytes(dir / "out/meshes/materials/skin.png"), kImage);
  EXPECT_EQ(readFileBytes(dir / "out/meshes/materials/skin.mtl"),
            readFileBytes(dir / "in/meshes/materials/skin.mtl"));
  // The frames were not edited: their files are the input's, byte for byte.
  for (const Frame& frame : loaded.frames)
    EXPECT_EQ(readFileBytes(dir / "out/meshes" / frame.meshFileName),
              readFileBytes(dir / "in/meshes" / frame.meshFileName));
}

// The textured folder with the first frame's mtllib replaced by `statement` and a library
// `a.mtl` whose map_Kd is `texture`.
Sequence withLibrary(const fs::path& in, const std::string& statement, const std::string& texture,
                     FolderLayout layout = FolderLayout::Subfolders) {
  Sequence s = test::makeTexturedSequence({.frames = 2});
  test::writeTexturedFolder(s, in, kImage);
  Sequence loaded = loadSequence(in);
  const fs::path meshes = layout == FolderLayout::Subfolders ? in / "meshes" : in;
  auto a = std::make_shared<SurfaceAttributes>(*loaded.frames[0].surface);
  a->materialLibraries = {statement};
  a->sourceFolder = meshes;
  loaded.frames[0].surface = a;
  loaded.layout = layout;
  writeFileBytes(meshes / "a.mtl", "newmtl m\nmap_Kd " + texture + "\nmap_Ks b.png\n");
  writeFileBytes(meshes / "b.png", "b");
  return loaded;
}

TEST(FormatsMaterialFiles, MissingFilesAreWarningsNotFailures) {
  test::ScratchDir dir;
  const Sequence s = withLibrary(dir / "in", "a.mtl none.mtl", "gone.png");
  std::vector<std::string> warnings;
  saveSequence(s, dir / "out", dir / "in", {}, {}, &warnings);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_THAT(warnings[0], HasSubstr("a.mtl: texture 'gone.png' not copied"));
  EXPECT_THAT(warnings[1], HasSubstr("frame_0000.obj: material library 'none.mtl' not copied"));
  EXPECT_THAT(warnings[1], HasSubstr((dir / "in/meshes/none.mtl").string() + " not found"));
  EXPECT_TRUE(fs::exists(dir / "out/meshes/a.mtl"));
  EXPECT_TRUE(fs::exists(dir / "out/meshes/b.png"));
  EXPECT_TRUE(fs::exists(dir / "out/meshes/materials/skin.png"));  // frame 1's library
}

TEST(FormatsMaterialFiles, NamesNeverSendACopyOutOfTheSavedFolder) {
  test::ScratchDir dir;
  test::writeText(dir / "secret.png", "outside");
  const Sequence s = withLibrary(dir / "in", "a.mtl", "../../secret.png");
  std::vector<std::string> warnings;
  saveSequence(s, dir / "out", dir / "in", {}, {}, &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr("texture '../../secret.png' not copied: an absolute name"));
  EXPECT_EQ(filesBelow(dir.path()).size(),
            filesBelow(dir / "in").size() + filesBelow(dir / "out").size() + 1);
  // An absolute library stays where it is (the saved mesh still names it).
  const Sequence absolute = withLibrary(dir / "in2", (dir / "in/meshes/a.mtl").string(), "b.png");
  warnings.clear();
  saveSequence(absolute, dir / "out2", dir / "in2", {}, {}, &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr("an absolute name or one with '..'"));
}

TEST(FormatsMaterialFiles, NamesTheSaveWritesItselfAreNotTaken) {
  test::ScratchDir dir;
  // Flat layout: a "texture" named settings.xml, one named like a frame file, one that
  // would read as a frame when the folder opens again.
  Sequence s = withLibrary(dir / "in", "a.mtl", "settings.xml", FolderLayout::Flat);
  writeFileBytes(dir / "in/a.mtl",
                 "newmtl m\nmap_Kd settings.xml\nmap_Ka frame_0001.obj\n"
                 "map_Ks extra.ply\nmap_d centers/frame_0000.xyz\n");
  for (const char* name : {"settings.xml", "frame_0001.obj", "extra.ply", "centers/frame_0000.xyz"})
    if (!fs::exists(dir / "in" / name)) test::writeText(dir / "in" / name, "not a texture");
  std::vector<std::string> warnings;
  saveSequence(s, dir / "out", dir / "in", {}, {}, &warnings);
  EXPECT_EQ(warnings.size(), 4u);
  for (const std::string& w : warnings)
    EXPECT_THAT(w, HasSubstr("not copied: the saved folder has another file named"));
  EXPECT_EQ(loadSequence(dir / "out").frameCount(), 2);
  EXPECT_THAT(readFileBytes(dir / "out/settings.xml"), HasSubstr("fps"));
}

TEST(FormatsMaterialFiles, WindowsNamesAndFramesMadeInMemory) {
  test::ScratchDir dir;
  Sequence s = withLibrary(dir / "in", "materials\\skin.mtl", "b.png");
  auto inMemory = std::make_shared<SurfaceAttributes>(*s.frames[1].surface);
  inMemory->sourceFolder.clear();
  s.frames[1].surface = inMemory;
  std::vector<std::string> warnings;
  saveSequence(s, dir / "out", dir / "in", {}, {}, &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr("frame_0001.obj: material library 'materials/skin.mtl' not "
                                     "copied: the frame was not read from a folder"));
  EXPECT_TRUE(fs::exists(dir / "out/meshes/materials/skin.mtl"));
  EXPECT_TRUE(fs::exists(dir / "out/meshes/materials/skin.png"));
}

TEST(FormatsMaterialFiles, ACancelWhileCopyingLeavesNothing) {
  test::ScratchDir dir;
  test::writeTexturedFolder(test::makeTexturedSequence({}), dir / "in", kImage);
  const Sequence loaded = loadSequence(dir / "in");
  const Progress cancel = [](double, std::string_view stage) {
    return stage != "copying materials";
  };
  EXPECT_THROW(saveSequence(loaded, dir / "out", dir / "in", cancel), Cancelled);
  EXPECT_EQ(filesBelow(dir.path()), [&] {
    std::vector<std::string> in = filesBelow(dir / "in");
    for (std::string& name : in)
      name = "in/" + name;
    return in;
  }());
}

TEST(FormatsMaterialFiles, OneStatementMayNameSeveralLibraries) {
  test::ScratchDir dir;
  test::writeText(dir / "a.mtl", "");
  test::writeText(dir / "b c.mtl", "");
  EXPECT_THAT(materialLibraryNames(dir.path(), "a.mtl b.mtl"),
              ::testing::ElementsAre("a.mtl", "b.mtl"));
  EXPECT_THAT(materialLibraryNames(dir.path(), "b c.mtl"), ::testing::ElementsAre("b c.mtl"));
}

}  // namespace
}  // namespace tvm
