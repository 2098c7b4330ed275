#include "pipeline/formats/material_files.h"

#include <algorithm>
#include <optional>
#include <set>

#include "pipeline/formats/material_library.h"
#include "pipeline/formats/text_scan.h"
#include "pipeline/model/error.h"

namespace tvm {

namespace fs = std::filesystem;

namespace {

// `name` as a path below the folder it is relative to (slashes for a Windows name's
// backslashes), or nothing when it is absolute, empty or has a `..` part.
std::optional<fs::path> relativeBelow(const std::string& name) {
  std::string slashed = name;
  std::replace(slashed.begin(), slashed.end(), '\\', '/');
  const fs::path path(slashed);
  if (path.empty() || path.has_root_name() || path.has_root_directory()) return std::nullopt;
  for (const fs::path& part : path)
    if (part == "..") return std::nullopt;
  const fs::path normal = path.lexically_normal();
  if (!normal.has_filename() || normal == ".") return std::nullopt;
  return normal;
}

bool isFile(const fs::path& file) {
  std::error_code ec;
  return fs::is_regular_file(file, ec);
}

// Collects the files of one frame's libraries, each source once.
class Collector {
 public:
  explicit Collector(std::vector<std::string>& warnings) : warnings_(warnings) {}

  void library(const SurfaceAttributes& a, const std::string& name, const std::string& frame) {
    const std::string what = frame + ": material library '" + name + "'";
    if (a.sourceFolder.empty()) {
      if (seenNames_.insert(name).second)
        warnings_.push_back(what + " not copied: the frame was not read from a folder");
      return;
    }
    const fs::path source = resolveMaterialPath(a.sourceFolder, name);
    if (!seen_.insert(source).second) return;
    if (!add(source, relativeBelow(name), what)) return;
    const fs::path relative = files_.back().relative;
    MaterialLibrary library;
    try {
      library = readMaterialLibrary(source);
    } catch (const Error& e) {
      warnings_.push_back(what + ": its textures are not copied (" + e.what() + ")");
      return;
    }
    for (const std::string& texture : library.textureFiles()) {
      const fs::path textureSource = resolveMaterialPath(source.parent_path(), texture);
      if (!seen_.insert(textureSource).second) continue;
      std::optional<fs::path> below = relativeBelow(texture);
      if (below) below = (relative.parent_path() / *below).lexically_normal();
      add(textureSource, below, source.filename().string() + ": texture '" + texture + "'");
    }
  }

  std::vector<MaterialFile> take() { return std::move(files_); }

 private:
  bool add(const fs::path& source, const std::optional<fs::path>& relative,
           const std::string& what) {
    if (!relative) {
      warnings_.push_back(what +
                          " not copied: an absolute name or one with '..' (the saved file still "
                          "names it)");
      return false;
    }
    if (!isFile(source)) {
      warnings_.push_back(what + " not copied: " + source.string() + " not found");
      return false;
    }
    files_.push_back({source, *relative});
    return true;
  }

  std::vector<std::string>& warnings_;
  std::set<fs::path> seen_;
  std::set<std::string> seenNames_;
  std::vector<MaterialFile> files_;
};

}  // namespace

std::vector<std::string> materialLibraryNames(const fs::path& folder,
                                              const std::string& statement) {
  if (statement.empty()) return {};
  if (!folder.empty() && isFile(resolveMaterialPath(folder, statement))) return {statement};
  std::vector<std::string> names;
  const char* p = statement.data();
  const char* const end = p + statement.size();
  while ((p = scan::skipBlanks(p, end)) < end) {
    const std::string_view word = scan::tokenAt(p, end);
    names.emplace_back(word);
    p += word.size();
  }
  return names;
}

std::vector<MaterialFile> materialFiles(const Sequence& sequence,
                                        std::vector<std::string>& warnings) {
  Collector collector(warnings);
  for (size_t f = 0; f < sequence.frames.size(); ++f) {
    const Frame& frame = sequence.frames[f];
    if (!frame.surface) continue;
    const std::string label =
        frame.meshFileName.empty() ? "frame " + std::to_string(f) : frame.meshFileName;
    for (const std::string& statement : frame.surface->materialLibraries)
      for (const std::string& name : materialLibraryNames(frame.surface->sourceFolder, statement))
        collector.library(*frame.surface, name, label);
  }
  return collector.take();
}

void copyMaterialFiles(const std::vector<MaterialFile>& files, const fs::path& meshFolder,
                       const std::function<bool(const fs::path&)>& reserved,
                       std::vector<std::string>& warnings, const Progress& progress, double from,
                       double to) {
  std::set<fs::path> written;
  for (size_t i = 0; i < files.size(); ++i) {
    report(progress, from + (to - from) * static_cast<double>(i) / files.size(),
           "copying materials");
    const MaterialFile& file = files[i];
    if ((reserved && reserved(file.relative)) || !written.insert(file.relative).second) {
      warnings.push_back(file.source.string() + " not copied: the saved folder has another " +
                         "file named " + file.relative.string());
      continue;
    }
    const fs::path target = meshFolder / file.relative;
    std::error_code ec;
    fs::create_directories(target.parent_path(), ec);
    if (!ec) fs::copy_file(file.source, target, ec);
    if (ec)
      throw Error(target.string() + ": cannot copy " + file.source.string() + " (" + ec.message() +
                  ")");
  }
}

}  // namespace tvm
