#pragma once
// The files a sequence's materials need, copied by a save beside its meshes: every material
// library the frames' mtllib statements name (relative to the folder each frame was read
// from) and every texture file those libraries name (relative to the library), at the same
// relative paths, each once, byte for byte. A save is atomic, so the copies go into its
// temporary folder with the meshes. Names read from files never send a copy out of the saved
// folder: an absolute name or one with `..` is left where it is (an absolute one still
// resolves from the saved mesh; a warning says so either way), as is a file whose name the
// save's own files take, or one that does not exist — a warning, never a failed save.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "pipeline/model/progress.h"
#include "pipeline/model/sequence.h"

namespace tvm {

struct MaterialFile {
  std::filesystem::path source;    // where it is read from
  std::filesystem::path relative;  // where it goes, relative to the saved mesh folder
};

// The libraries and textures the frames name that can be copied, each once (libraries
// first, each followed by its textures), and warnings for those that cannot.
std::vector<MaterialFile> materialFiles(const Sequence& sequence,
                                        std::vector<std::string>& warnings);

// The names an mtllib statement holds: the whole text when a file of that name exists in
// `folder`, else its blank-separated words (`mtllib a.mtl b.mtl`).
std::vector<std::string> materialLibraryNames(const std::filesystem::path& folder,
                                              const std::string& statement);

// Copies `files` into `meshFolder`; a file whose destination `reserved` says the save writes
// itself (given the path relative to `meshFolder`) or that another file already took is
// skipped with a warning. Throws Error naming the file when a copy fails, Cancelled when
// `progress` (from `from` to `to`) asks to stop.
void copyMaterialFiles(const std::vector<MaterialFile>& files,
                       const std::filesystem::path& meshFolder,
                       const std::function<bool(const std::filesystem::path&)>& reserved,
                       std::vector<std::string>& warnings, const Progress& progress = {},
                       double from = 0.0, double to = 1.0);

}  // namespace tvm
