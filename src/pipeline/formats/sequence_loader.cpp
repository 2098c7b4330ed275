#include "pipeline/formats/sequence_loader.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "pipeline/formats/centers_file.h"
#include "pipeline/formats/mesh_file.h"
#include "pipeline/formats/natural_order.h"
#include "pipeline/formats/parallel_frames.h"
#include "pipeline/formats/settings_xml.h"
#include "pipeline/formats/tracker_file_name.h"
#include "pipeline/formats/tracker_transforms.h"
#include "pipeline/model/error.h"

namespace tvm {

namespace fs = std::filesystem;

namespace {

// Names of the regular files in `folder` accepted by `keep`, in natural order. Hidden files
// (".DS_Store", a save in progress) are never frames.
template <typename Keep>
std::vector<std::string> listFiles(const fs::path& folder, Keep keep) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name.front() == '.') continue;
    std::error_code typeError;
    if (!entry.is_regular_file(typeError)) continue;
    if (keep(entry.path())) names.push_back(name);
  }
  if (ec) throw Error(folder.string() + ": cannot list the folder (" + ec.message() + ")");
  sortByLastNumber(names);
  return names;
}

std::string folderName(const fs::path& folder) {
  const fs::path normal = fs::absolute(folder).lexically_normal();
  const fs::path name = normal.has_filename() ? normal.filename() : normal.parent_path().filename();
  return name.string();
}

bool isTransformsFile(const fs::path& file) {
  const auto name = parseTrackerFileName(file.filename().string());
  return name && name->kind == "transform" && file.extension() == ".txt";
}

// A `tvm track` output folder whose run was interrupted has centers for its finished frames
// only (its tracking.json says so): say that, and how to finish it, rather than that files
// are missing.
void throwIfInterruptedRun(const fs::path& folder, size_t frameCount) {
  std::ifstream in(folder / "tracking.json");
  if (!in) return;
  const nlohmann::json report = nlohmann::json::parse(in, nullptr, false);
  if (!report.is_object() || report.value("complete", true)) return;
  const std::string done = std::to_string(report.value("frames_done", 0));
  const std::string input = report.value("input", std::string("<sequence>"));
  throw Error(folder.string() + ": an incomplete `tvm track` run (" + done + " of " +
              std::to_string(frameCount) +
              " frames tracked; its tracking.json says incomplete); finish it with `tvm track " +
              input + " --resume " + folder.string() + "`");
}

}  // namespace

Sequence loadSequence(const fs::path& folder, const Progress& progress,
                      std::vector<std::string>* warnings) {
  std::error_code ec;
  if (!fs::exists(folder, ec))
    throw Error(folder.string() + ": folder not found (expected a sequence folder)");
  if (!fs::is_directory(folder, ec))
    throw Error(folder.string() + ": not a folder (expected a sequence folder)");

  Sequence sequence;
  sequence.name = folderName(folder);
  const fs::path meshesDir = folder / "meshes";
  sequence.layout = fs::is_directory(meshesDir, ec) ? FolderLayout::Published : FolderLayout::Flat;
  const fs::path meshFolder = sequence.layout == FolderLayout::Published ? meshesDir : folder;

  const std::vector<std::string> meshNames =
      listFiles(meshFolder, [](const fs::path& p) { return isMeshFile(p); });
  if (meshNames.empty())
    throw Error(meshFolder.string() + ": no mesh files (expected *.obj, *.ply or *.off" +
                (sequence.layout == FolderLayout::Flat ? " here or in a meshes/ subfolder)" : ")"));
  const size_t frameCount = meshNames.size();

  const fs::path centersDir = folder / "centers";
  std::vector<std::string> centersNames;
  std::vector<std::string> transformsNames;
  if (fs::is_directory(centersDir, ec)) {
    centersNames = listFiles(
        centersDir, [](const fs::path& p) { return centersFormatOf(p) != CentersFormat::None; });
    transformsNames = listFiles(centersDir, isTransformsFile);
  }
  if (!centersNames.empty()) {
    const auto bins = std::count_if(centersNames.begin(), centersNames.end(), [](const auto& n) {
      return centersFormatOf(n) == CentersFormat::Bin;
    });
    if (bins != 0 && static_cast<size_t>(bins) != centersNames.size())
      throw Error(centersDir.string() + ": both .bin and .xyz centers files (" +
                  std::to_string(bins) + " .bin, " + std::to_string(centersNames.size() - bins) +
                  " .xyz; expected one format)");
    sequence.centersFormat = bins != 0 ? CentersFormat::Bin : CentersFormat::Xyz;
    if (centersNames.size() < frameCount) throwIfInterruptedRun(folder, frameCount);
    if (centersNames.size() != frameCount)
      throw Error(centersDir.string() + ": " + std::to_string(centersNames.size()) +
                  " centers files for " + std::to_string(frameCount) +
                  " mesh files (expected one per frame)");
  }
  if (!transformsNames.empty() && transformsNames.size() != frameCount)
    throw Error(centersDir.string() + ": " + std::to_string(transformsNames.size()) +
                " transform files for " + std::to_string(frameCount) +
                " mesh files (expected one per frame)");

  const fs::path settingsFile = folder / "settings.xml";
  if (sequence.layout == FolderLayout::Published || fs::exists(settingsFile, ec)) {
    const SequenceSettings settings = readSettingsXml(settingsFile);
    sequence.fps = settings.fps;
    if (!settings.warning.empty() && warnings) warnings->push_back(settings.warning);
  }

  sequence.frames.resize(frameCount);
  forEachFrameInParallel(
      frameCount,
      [&](size_t i) {
        Frame& frame = sequence.frames[i];
        frame.meshFileName = meshNames[i];
        try {
          Mesh mesh = readMesh(meshFolder / meshNames[i]);
          frame.vertices = std::move(mesh.vertices);
          frame.triangles = std::move(mesh.triangles);
          if (!centersNames.empty()) {
            frame.centersFileName = centersNames[i];
            frame.centers = readCenters(centersDir / centersNames[i]);
          }
          if (!transformsNames.empty()) {
            frame.transformsFileName = transformsNames[i];
            frame.centerTransforms = readTrackerTransforms(centersDir / transformsNames[i]);
            if (frame.centers && frame.centerTransforms->size() != size_t(frame.centers->rows()))
              throw Error((centersDir / transformsNames[i]).string() + ": " +
                          std::to_string(frame.centerTransforms->size()) +
                          " transforms, expected " + std::to_string(frame.centers->rows()) +
                          " (one per center of " + centersNames[i] + ")");
          }
        } catch (const Cancelled&) {
          throw;
        } catch (const Error& e) {
          throw Error("frame " + std::to_string(i) + ": " + e.what());
        }
      },
      progress, "loading frames");

  if (sequence.hasCenters()) {
    const Eigen::Index k = sequence.frames.front().centers->rows();
    for (size_t i = 1; i < frameCount; ++i) {
      const Frame& frame = sequence.frames[i];
      if (frame.centers->rows() != k)
        throw Error(
            "frame " + std::to_string(i) + ": " + (centersDir / frame.centersFileName).string() +
            " has " + std::to_string(frame.centers->rows()) + " centers, expected " +
            std::to_string(k) + " as in frame 0 (" + sequence.frames.front().centersFileName + ")");
    }
  }
  sequence.validate();
  return sequence;
}

}  // namespace tvm
