#pragma once
// Saves a sequence as a new folder in the layout it was read from (original file names,
// centers in their original format, the tracker's transform files, settings.xml with the
// frame rate). A save never overwrites anything: it goes to a new folder, atomically.
#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "pipeline/model/progress.h"
#include "pipeline/model/sequence.h"

namespace tvm {

// `<parent of input>/<input name>_<YYYYMMDD-HHMMSS>` (local time), the published editor's
// convention for a save beside the input.
std::filesystem::path defaultSaveFolder(const std::filesystem::path& input,
                                        std::chrono::system_clock::time_point now);

// Writes everything into a hidden temporary folder beside `target` and renames it to
// `target` at the end, so `target` appears complete or not at all; on failure or cancel
// the temporary folder is removed. A save that is killed cannot remove it: the next save
// into the same parent folder does (removeStaleTemporaries, hidden_temporaries.h: only the
// ones no live process holds). Throws Error when `target` exists, is `inputFolder` or
// lies inside it (`inputFolder` may be empty), or its parent folder does not exist; throws
// Cancelled when `progress` returns false. `addFiles`, when given, writes further files (an
// edit log, a tracking report) into the temporary folder before the rename, so they appear
// with the frames or not at all. Each frame's surface attributes are written with its mesh
// as they are, and the material libraries and textures they name are copied beside the
// meshes (material_files.h; what could not be copied is appended to `warnings` when given).
// Returns the written folder.
std::filesystem::path saveSequence(
    const Sequence& sequence, const std::filesystem::path& target,
    const std::filesystem::path& inputFolder, const Progress& progress = {},
    const std::function<void(const std::filesystem::path& folder)>& addFiles = {},
    std::vector<std::string>* warnings = nullptr);

}  // namespace tvm
