#include "pipeline/formats/sequence_files.h"

#include "pipeline/formats/material_files.h"

namespace tvm {

namespace fs = std::filesystem;

std::vector<fs::path> sequenceFiles(const fs::path& folder, const Sequence& sequence) {
  const fs::path meshFolder =
      sequence.layout == FolderLayout::Subfolders ? folder / "meshes" : folder;
  const fs::path centersFolder = folder / "centers";
  std::vector<fs::path> candidates;
  for (const Frame& frame : sequence.frames) {
    candidates.push_back(meshFolder / frame.meshFileName);
    if (!frame.centersFileName.empty()) candidates.push_back(centersFolder / frame.centersFileName);
    if (!frame.transformsFileName.empty())
      candidates.push_back(centersFolder / frame.transformsFileName);
  }
  // The material libraries and textures the meshes name (the ones a save copies along).
  std::vector<std::string> unused;
  for (const MaterialFile& file : materialFiles(sequence, unused))
    candidates.push_back(meshFolder / file.relative);
  for (const char* name : {"settings.xml", "tracking.json", "edits.json"})
    candidates.push_back(folder / name);
  candidates.push_back(folder / "ground_truth" / "bones.json");

  std::vector<fs::path> files;
  for (fs::path& file : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(file, ec)) files.push_back(std::move(file));
  }
  return files;
}

uintmax_t sequenceBytesOnDisk(const fs::path& folder, const Sequence& sequence) {
  uintmax_t bytes = 0;
  for (const fs::path& file : sequenceFiles(folder, sequence)) {
    std::error_code ec;
    const uintmax_t size = fs::file_size(file, ec);
    if (!ec) bytes += size;
  }
  return bytes;
}

}  // namespace tvm
