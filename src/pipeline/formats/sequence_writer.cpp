#include "pipeline/formats/sequence_writer.h"

#include <fcntl.h>
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "pipeline/formats/centers_file.h"
#include "pipeline/formats/hidden_temporaries.h"
#include "pipeline/formats/material_files.h"
#include "pipeline/formats/mesh_file.h"
#include "pipeline/formats/parallel_frames.h"
#include "pipeline/formats/settings_xml.h"
#include "pipeline/formats/tracker_transforms.h"
#include "pipeline/formats/writer_lock.h"
#include "pipeline/model/error.h"

namespace tvm {

namespace fs = std::filesystem;

namespace {

std::string padded(size_t index) {
  char buffer[24];
  std::snprintf(buffer, sizeof buffer, "%04zu", index);
  return buffer;
}

// The names each frame's files get: the ones they were read from, or defaults.
struct FrameNames {
  std::string mesh;
  std::string centers;     // empty: no centers
  std::string transforms;  // empty: none
};

std::vector<FrameNames> planNames(const Sequence& sequence) {
  std::vector<FrameNames> names(sequence.frames.size());
  std::set<std::string> meshNames;
  std::set<std::string> centersNames;
  const auto checkPlain = [](const std::string& name, size_t frame, const char* what) {
    const fs::path p(name);
    if (p.filename() != p || name == "." || name == "..")
      throw Error("frame " + std::to_string(frame) + ": " + what + " file name '" + name +
                  "' is not a plain file name");
  };
  for (size_t i = 0; i < sequence.frames.size(); ++i) {
    const Frame& frame = sequence.frames[i];
    FrameNames& n = names[i];
    n.mesh = frame.meshFileName.empty() ? "mesh_" + padded(i) + ".obj" : frame.meshFileName;
    checkPlain(n.mesh, i, "mesh");
    if (!isMeshFile(n.mesh))
      throw Error("frame " + std::to_string(i) + ": mesh file name '" + n.mesh +
                  "' has no mesh extension (expected .obj, .ply or .off)");
    if (!meshNames.insert(n.mesh).second)
      throw Error("frame " + std::to_string(i) + ": mesh file name '" + n.mesh +
                  "' is used by an earlier frame (expected unique names)");
    if (frame.centers) {
      const char* ext = sequence.centersFormat == CentersFormat::Xyz ? ".xyz" : ".bin";
      n.centers = frame.centersFileName.empty() ? "mesh_" + padded(i) + ext : frame.centersFileName;
      checkPlain(n.centers, i, "centers");
      if (centersFormatOf(n.centers) == CentersFormat::None)
        throw Error("frame " + std::to_string(i) + ": centers file name '" + n.centers +
                    "' has no centers extension (expected .bin or .xyz)");
      if (!centersNames.insert(n.centers).second)
        throw Error("frame " + std::to_string(i) + ": centers file name '" + n.centers +
                    "' is used by an earlier frame (expected unique names)");
    }
    if (frame.centerTransforms) {
      n.transforms = frame.transformsFileName.empty()
                         ? "transform_" + std::to_string(frame.centerTransforms->size()) + "_" +
                               padded(i) + ".txt"
                         : frame.transformsFileName;
      checkPlain(n.transforms, i, "transforms");
      if (!centersNames.insert(n.transforms).second)
        throw Error("frame " + std::to_string(i) + ": transforms file name '" + n.transforms +
                    "' clashes with another file in centers/ (expected unique names)");
    }
  }
  return names;
}

// Whether a material file at `relative` (to the mesh folder) would take the name of one of
// the save's own files: a frame's mesh, a file that would read as a frame when the folder
// opens again, and in the flat layout the folder-wide files and subfolders.
std::function<bool(const fs::path&)> reservedForSequence(const Sequence& sequence,
                                                         const std::vector<FrameNames>& names) {
  std::set<fs::path> meshes;
  for (const FrameNames& n : names)
    meshes.insert(n.mesh);
  const bool flat = sequence.layout == FolderLayout::Flat;
  return [meshes = std::move(meshes), flat](const fs::path& relative) {
    if (meshes.count(relative) || (relative.parent_path().empty() && isMeshFile(relative)))
      return true;
    if (!flat) return false;
    const fs::path first = *relative.begin();
    for (const char* own : {"centers", "ground_truth", "settings.xml", "edits.json",
                            "tracking.json", "tracking_state.bin"})
      if (first == own) return true;
    return false;
  };
}

bool isInside(const fs::path& child, const fs::path& parent) {
  auto c = child.begin();
  for (auto p = parent.begin(); p != parent.end(); ++p, ++c) {
    if (p->empty()) continue;  // a trailing separator
    if (c == child.end() || *c != *p) return false;
  }
  return true;
}

// A fresh hidden folder beside `target`, locked by this process until the save ends, so a
// later save beside it can tell it from a killed save's leftover (hidden_temporaries.h).
struct TemporaryFolder {
  fs::path path;
  WriterLock lock;
};

TemporaryFolder makeTemporaryFolder(const fs::path& target) {
  std::random_device device;
  for (int attempt = 0; attempt < 100; ++attempt) {
    char suffix[16];
    std::snprintf(suffix, sizeof suffix, "%06x", device() & 0xffffffu);
    const fs::path temporary =
        target.parent_path() / partialFolderName(target.filename().string(), suffix);
    std::error_code ec;
    if (!fs::create_directory(temporary, ec)) {
      if (ec) throw Error(temporary.string() + ": cannot create the folder (" + ec.message() + ")");
      continue;  // the name is taken
    }
    // A cleaner beside it may take the folder in the instant before the lock (it is not yet
    // anyone's): then it is gone or being removed, and another name is tried.
    if (std::optional<WriterLock> lock = WriterLock::tryAcquire(temporary))
      return {temporary, std::move(*lock)};
  }
  throw Error(target.string() + ": cannot find a free temporary folder name beside it");
}

// Renames without ever replacing: a folder that appeared at `target` meanwhile stays.
void renameNoReplace(const fs::path& from, const fs::path& to) {
#if defined(__linux__) && defined(RENAME_NOREPLACE)
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return;
  if (errno != EINVAL && errno != ENOSYS)
    throw Error(to.string() + ": cannot move the saved folder into place (" + std::strerror(errno) +
                ")");
#endif
  std::error_code ec;
  if (fs::exists(to, ec)) throw Error(to.string() + ": already exists (expected a new folder)");
  fs::rename(from, to, ec);
  if (ec)
    throw Error(to.string() + ": cannot move the saved folder into place (" + ec.message() + ")");
}

// Removes the temporary folder unless the save completed; the lock is released after that
// (members are destroyed after the destructor's body), so no cleaner races the removal.
struct TemporaryFolderGuard {
  TemporaryFolder folder;
  bool keep = false;
  ~TemporaryFolderGuard() {
    if (keep) return;
    std::error_code ec;
    fs::remove_all(folder.path, ec);
  }
};

}  // namespace

fs::path defaultSaveFolder(const fs::path& input, std::chrono::system_clock::time_point now) {
  const fs::path normal = fs::absolute(input).lexically_normal();
  const fs::path folder = normal.has_filename() ? normal : normal.parent_path();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  std::tm local{};
  localtime_r(&t, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  return folder.parent_path() / (folder.filename().string() + "_" + stamp);
}

fs::path saveSequence(const Sequence& sequence, const fs::path& target, const fs::path& inputFolder,
                      const Progress& progress,
                      const std::function<void(const fs::path& folder)>& addFiles,
                      std::vector<std::string>* warnings) {
  if (target.empty()) throw Error("save: no target folder given");
  const fs::path absoluteTarget = fs::absolute(target).lexically_normal();
  const fs::path cleanTarget =
      absoluteTarget.has_filename() ? absoluteTarget : absoluteTarget.parent_path();
  if (!inputFolder.empty()) {
    const fs::path input = fs::weakly_canonical(fs::absolute(inputFolder));
    const fs::path resolved = fs::weakly_canonical(cleanTarget);
    if (isInside(resolved, input))
      throw Error(cleanTarget.string() + ": is the input folder or inside it (" + input.string() +
                  "; expected a folder outside the input)");
  }
  std::error_code ec;
  if (fs::exists(fs::symlink_status(cleanTarget, ec)))
    throw Error(cleanTarget.string() + ": already exists (expected a new folder)");
  const fs::path parent = cleanTarget.parent_path();
  if (!fs::is_directory(parent, ec))
    throw Error(parent.string() + ": folder not found (expected the parent of the save folder)");

  sequence.validate();
  const std::vector<FrameNames> names = planNames(sequence);
  std::vector<std::string> notes;
  const std::vector<MaterialFile> materials = materialFiles(sequence, notes);

  // Partial folders of saves that were killed (and temporaries of killed writes) beside it.
  removeStaleTemporaries(parent);
  TemporaryFolderGuard guard{makeTemporaryFolder(cleanTarget)};
  const fs::path& folder = guard.folder.path;
  const fs::path meshFolder =
      sequence.layout == FolderLayout::Subfolders ? folder / "meshes" : folder;
  const fs::path centersFolder = folder / "centers";
  fs::create_directories(meshFolder);
  const bool anyCentersFolder =
      sequence.hasCenters() ||
      std::any_of(sequence.frames.begin(), sequence.frames.end(),
                  [](const Frame& f) { return f.centerTransforms.has_value(); });
  if (anyCentersFolder) fs::create_directories(centersFolder);

  const double framesDone = materials.empty() ? 0.99 : 0.9;
  forEachFrameInParallel(
      sequence.frames.size(),
      [&](size_t i) {
        const Frame& frame = sequence.frames[i];
        writeMesh(meshFolder / names[i].mesh, frame.vertices, frame.triangles, frame.surface.get());
        if (frame.centers) writeCenters(centersFolder / names[i].centers, *frame.centers);
        if (frame.centerTransforms)
          writeTrackerTransforms(centersFolder / names[i].transforms, *frame.centerTransforms);
      },
      progress, "saving frames", 0.0, framesDone);
  copyMaterialFiles(materials, meshFolder, reservedForSequence(sequence, names), notes, progress,
                    framesDone, 0.99);
  writeSettingsXml(folder / "settings.xml", sequence.fps);
  if (addFiles) addFiles(folder);
  report(progress, 1.0, "saving frames");

  renameNoReplace(folder, cleanTarget);
  guard.keep = true;
  if (warnings) warnings->insert(warnings->end(), notes.begin(), notes.end());
  return cleanTarget;
}

}  // namespace tvm
