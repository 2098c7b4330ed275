// Material libraries (formats/material_library.h): reading never fails, so any bytes give a
// library and nothing is thrown; every texture it lists is one a material names. Heap bound
// 32 × the input: a 7-byte "newmtl\n" is a material record of ~80 bytes in a growing vector.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "pipeline/formats/material_library.h"
#include "support/heap_bound.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const tvm::fuzz::HeapBound bound(size, 32);
  const tvm::MaterialLibrary library =
      tvm::parseMaterialLibrary({reinterpret_cast<const char*>(data), size});
  for (const std::string& file : library.textureFiles()) {
    const bool named = std::any_of(
        library.materials.begin(), library.materials.end(), [&](const tvm::Material& m) {
          return std::any_of(m.textures.begin(), m.textures.end(),
                             [&](const tvm::MaterialTexture& t) { return t.file == file; });
        });
    if (!named || file.empty()) {
      std::fprintf(stderr, "material library lists texture '%s' no material names\n", file.c_str());
      std::abort();
    }
  }
  for (const tvm::Material& m : library.materials)
    if (const std::string* map = m.diffuseMap(); map && map->empty()) std::abort();
  return 0;
}
