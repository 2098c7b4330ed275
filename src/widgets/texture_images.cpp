#include "widgets/texture_images.h"

#include <vtkImageData.h>
#include <vtkImageReader2.h>
#include <vtkImageReader2Factory.h>
#include <vtkPointData.h>
#include <vtkTexture.h>

#include "pipeline/formats/material_files.h"
#include "pipeline/model/error.h"

namespace tvm {

namespace fs = std::filesystem;

namespace {

vtkSmartPointer<vtkTexture> readTexture(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return nullptr;
  vtkSmartPointer<vtkImageReader2> reader =
      vtk::TakeSmartPointer(vtkImageReader2Factory::CreateImageReader2(file.c_str()));
  if (!reader) return nullptr;  // not a format VTK reads
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3] = {0, 0, 0};
  image->GetDimensions(dims);
  if (dims[0] <= 0 || dims[1] <= 0 || image->GetPointData()->GetScalars() == nullptr)
    return nullptr;
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInputData(image);
  texture->InterpolateOn();
  texture->RepeatOn();  // coordinates outside 0 … 1 wrap, as modelling tools show them
  texture->MipmapOn();
  return texture;
}

}  // namespace

const MaterialLibrary* TextureImages::library(const fs::path& file) {
  auto it = libraries_.find(file);
  if (it == libraries_.end()) {
    std::optional<MaterialLibrary> read;
    try {
      read = readMaterialLibrary(file);
    } catch (const Error&) {
    }
    if (libraries_.size() > 64) libraries_.clear();  // a bound for long sessions
    it = libraries_.emplace(file, std::move(read)).first;
  }
  return it->second ? &*it->second : nullptr;
}

vtkTexture* TextureImages::image(const fs::path& file) {
  for (auto it = images_.begin(); it != images_.end(); ++it)
    if (it->first == file) {
      images_.splice(images_.begin(), images_, it);
      return images_.front().second;
    }
  images_.emplace_front(file, readTexture(file));
  while (images_.size() > keep_)
    images_.pop_back();
  return images_.front().second;
}

vtkTexture* TextureImages::diffuse(const SurfaceAttributes& attributes, const std::string& name) {
  problem_.clear();
  if (attributes.sourceFolder.empty()) return nullptr;
  for (const std::string& statement : attributes.materialLibraries)
    for (const std::string& libraryName :
         materialLibraryNames(attributes.sourceFolder, statement)) {
      const fs::path file = resolveMaterialPath(attributes.sourceFolder, libraryName);
      const MaterialLibrary* library = this->library(file);
      if (!library) problem_ = file.string() + " could not be read";
      const Material* material = library ? library->find(name) : nullptr;
      if (!material) continue;
      const std::string* map = material->diffuseMap();
      if (!map) return nullptr;
      const fs::path imageFile = resolveMaterialPath(file.parent_path(), *map);
      vtkTexture* texture = image(imageFile);
      if (!texture) problem_ = imageFile.string() + " could not be read";
      return texture;
    }
  return nullptr;
}

}  // namespace tvm
