#pragma once
// The files on disk that make up a loaded sequence — what `tvm info` counts as its bytes on
// disk: every frame's mesh, centers and transforms file, the material libraries and textures
// its meshes name (material_files.h), and beside them settings.xml, tracking.json, edits.json
// and a generated sample's ground_truth/bones.json. Anything else
// in the folder (notes, renders, an archive of the scans) is not the sequence's.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "pipeline/model/sequence.h"

namespace tvm {

// The files of `sequence` (as loaded from `folder`) that exist, in frame order then the
// folder-wide ones. A name the loader made up without a file (frame 0's transforms of the
// reference tracker's output, sequence_loader.h) is left out.
std::vector<std::filesystem::path> sequenceFiles(const std::filesystem::path& folder,
                                                 const Sequence& sequence);

// Their total size in bytes.
uintmax_t sequenceBytesOnDisk(const std::filesystem::path& folder, const Sequence& sequence);

}  // namespace tvm
