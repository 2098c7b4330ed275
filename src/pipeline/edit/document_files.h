#pragma once
// The files an edit document keeps beside the input folder (which may be read-only, so the
// GUI hands in paths in its own data folder): the autosave — the edit log after every
// change, replayed to recover after a crash — and the paint mask sidecar, which brings a
// folder's mask back when it opens again. Both name the folder they belong to
// ("input_folder"), are written atomically, and a damaged or foreign one reads as none.
#include <filesystem>
#include <optional>

#include "pipeline/edit/edit_log.h"
#include "pipeline/edit/paint_mask.h"

namespace tvm {

// `folder` as the files record it: absolute and normalised, without a trailing separator.
std::string folderKey(const std::filesystem::path& folder);

// Throws Error naming the file when it cannot be written (its folder is created).
void writeAutosave(const std::filesystem::path& file, const std::filesystem::path& folder,
                   const EditLog& log);
// The autosaved log of `folder` in `file`, if there is one that reads.
std::optional<EditLog> readAutosave(const std::filesystem::path& file,
                                    const std::filesystem::path& folder);

// An empty mask removes the file. Throws Error naming the file when it cannot be written.
void writeMaskFile(const std::filesystem::path& file, const std::filesystem::path& folder,
                   const PaintMask& mask);
// The mask of `folder` in `file` if it reads and fits `centers` centers (validateMask).
std::optional<PaintMask> readMaskFile(const std::filesystem::path& file,
                                      const std::filesystem::path& folder, int centers);

}  // namespace tvm
