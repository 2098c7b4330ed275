#pragma once
// Reads a sequence folder into a Sequence. Two layouts are recognized:
//   subfolders (the published editor's): <seq>/meshes/*.{obj,ply,off}, optional
//              <seq>/centers/*.{bin,xyz} (and the reference tracker's
//              *transform_<K>_<i>.txt), optional <seq>/settings.xml;
//   flat:      mesh files directly in <seq>, optional <seq>/centers/ as above.
// Frames and centers files are paired in the natural order of the last number in their
// names (sortByLastNumber). The reference tracker writes no transforms file for its first
// frame: when the transforms files are one fewer than the frames and numbered as frames
// 1 … N − 1 (by the centers files' numbers, else by position), frame 0 gets identity
// transforms, named as the tracker would have named its file (which is not on disk, so a
// save writes a complete set), and a warning says so.
#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/model/progress.h"
#include "pipeline/model/sequence.h"

namespace tvm {

// Frames are parsed in parallel; `progress` is called on the calling thread only, and
// returning false throws Cancelled. Throws Error naming the folder, file or frame and what
// was expected; when several frames are bad, the first in frame order is reported. Notes
// that do not stop the load (no settings.xml, ...) are appended to `warnings` when given.
Sequence loadSequence(const std::filesystem::path& folder, const Progress& progress = {},
                      std::vector<std::string>* warnings = nullptr);

}  // namespace tvm
