#pragma once
// Wavefront material libraries (.mtl), as far as the workstation uses them: each material's
// name, its diffuse colour (Kd) and the texture files its statements name — every map_*
// (map_Kd, map_Ka, map_Bump, map_Pr, …), bump, disp, decal, refl and norm — with the
// statement's options (-s 1 1 1, -clamp on, -bm 0.5, …) passed over, so the rest of the line
// is the file name (spaces and all). A library is read to show a texture and to copy the
// files a save needs, never to stop either: a line it does not understand is skipped.
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tvm {

struct MaterialTexture {
  std::string statement;  // as written: "map_Kd", "bump"
  std::string file;       // as written, relative to the library's folder (or absolute)
};

struct Material {
  std::string name;
  std::optional<Eigen::Vector3f> diffuse;  // Kd r g b
  std::vector<MaterialTexture> textures;

  // The diffuse texture's file name (map_Kd), or null.
  const std::string* diffuseMap() const;
};

struct MaterialLibrary {
  std::vector<Material> materials;  // in file order; a repeated name: the first counts

  const Material* find(std::string_view name) const;  // null when there is none
  // Every texture file any material names, each once, in the order they come.
  std::vector<std::string> textureFiles() const;
};

MaterialLibrary parseMaterialLibrary(std::string_view text);
// Throws Error naming the file when it cannot be read.
MaterialLibrary readMaterialLibrary(const std::filesystem::path& file);

// Where a file name from an OBJ or a library points, resolved against `folder`: absolute
// names as they are; a name with backslashes (written on Windows) that does not exist as
// written is tried with slashes.
std::filesystem::path resolveMaterialPath(const std::filesystem::path& folder,
                                          const std::string& name);

}  // namespace tvm
