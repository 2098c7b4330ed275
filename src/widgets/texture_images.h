#pragma once
// The texture images a frame's materials name, read once: its material libraries (the
// pipeline's reader, materials resolved against the folder the mesh was read from) and the
// map_Kd images (VTK's reader factory: PNG, JPEG, BMP, TIFF, …), kept by path. A capture
// usually has one image per frame, so the most recent few images are kept and older ones
// dropped; one that cannot be read is remembered as such and not tried again.
#include <vtkSmartPointer.h>

#include <filesystem>
#include <list>
#include <map>
#include <optional>
#include <string>

#include "pipeline/formats/material_library.h"
#include "pipeline/model/surface_attributes.h"

class vtkTexture;

namespace tvm {

class TextureImages {
 public:
  explicit TextureImages(size_t keepImages = 8) : keep_(keepImages) {}

  // The image the material `name` of the frame's libraries has as map_Kd, or null (no
  // such material or map, or an image that cannot be read). The first library that has the
  // material counts.
  vtkTexture* diffuse(const SurfaceAttributes& attributes, const std::string& name);
  // What the last diffuse() that found nothing could not read, for a status message.
  const std::string& problem() const { return problem_; }

 private:
  const MaterialLibrary* library(const std::filesystem::path& file);
  vtkTexture* image(const std::filesystem::path& file);

  size_t keep_;
  std::map<std::filesystem::path, std::optional<MaterialLibrary>> libraries_;
  // Most recent first; a null texture is a file that could not be read.
  std::list<std::pair<std::filesystem::path, vtkSmartPointer<vtkTexture>>> images_;
  std::string problem_;
};

}  // namespace tvm
