// .mtl libraries: names, Kd and every texture statement with its options passed over (the
// rest of the line is the file, spaces and all); lines it does not understand are skipped;
// Windows names resolve with slashes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "formats_test_helpers.h"
#include "pipeline/formats/material_library.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

TEST(FormatsMaterialLibrary, MaterialsColoursAndTextureFiles) {
  const MaterialLibrary library = parseMaterialLibrary(
      "# Blender MTL File\r\nmap_Kd before_any_material.png\r\n"
      "newmtl skin tone\r\nNs 250\r\nKa 1.000000 1.000000 1.000000\r\n"
      "Kd 0.8 0.5 0.25\r\nmap_Kd -s 1 1 1 -o 0.5 -clamp on textures/skin albedo.png\r\n"
      "map_Bump -bm 0.3 normal.png\r\nbump -imfchan l bump.tga\r\nrefl -type sphere env.jpg\r\n"
      "\r\nnewmtl plain\nKd spectral red.rfl\nillum 2\nmap_Ka textures/skin albedo.png\n"
      "map_Kd\n");
  ASSERT_EQ(library.materials.size(), 2u);
  const Material& skin = library.materials[0];
  EXPECT_EQ(skin.name, "skin tone");
  ASSERT_TRUE(skin.diffuse);
  EXPECT_EQ(*skin.diffuse, Eigen::Vector3f(0.8f, 0.5f, 0.25f));
  ASSERT_TRUE(skin.diffuseMap());
  EXPECT_EQ(*skin.diffuseMap(), "textures/skin albedo.png");
  ASSERT_EQ(skin.textures.size(), 4u);
  EXPECT_EQ(skin.textures[1].statement, "map_Bump");
  EXPECT_EQ(skin.textures[1].file, "normal.png");
  EXPECT_EQ(skin.textures[2].file, "bump.tga");
  EXPECT_EQ(skin.textures[3].file, "env.jpg");
  const Material* plain = library.find("plain");
  ASSERT_TRUE(plain);
  EXPECT_FALSE(plain->diffuse);       // a spectral curve is not an rgb
  EXPECT_FALSE(plain->diffuseMap());  // an empty map_Kd names nothing
  EXPECT_FALSE(library.find("missing"));
  EXPECT_THAT(library.textureFiles(), ::testing::ElementsAre("textures/skin albedo.png",
                                                             "normal.png", "bump.tga", "env.jpg"));
}

TEST(FormatsMaterialLibrary, WindowsNamesResolveWithSlashes) {
  test::ScratchDir dir;
  test::writeText(dir / "textures/a.png", "png");
  EXPECT_EQ(resolveMaterialPath(dir.path(), "textures\\a.png"), dir / "textures/a.png");
  EXPECT_EQ(resolveMaterialPath(dir.path(), "/abs/b.png"), std::filesystem::path("/abs/b.png"));
  EXPECT_EQ(resolveMaterialPath(dir.path(), "b.png"), dir / "b.png");
}

TEST(FormatsMaterialLibrary, AnUnreadableLibraryNamesTheFile) {
  test::ScratchDir dir;
  const std::string msg = test::errorMessage([&] { readMaterialLibrary(dir / "none.mtl"); });
  EXPECT_THAT(msg, ::testing::HasSubstr("none.mtl"));
}

}  // namespace
}  // namespace tvm
