#include "pipeline/formats/sequence_loader.h"

#include <algorithm>
#include <charconv>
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
  // The file may be anyone's: fields of another type mean "not a run we can describe"
  // (json's value() would throw its own exception for them, past the callers' Error).
  if (!report.is_object()) return;
  const auto complete = report.find("complete");
  if (complete == report.end() || !complete->is_boolean() || complete->get<bool>()) return;
  const auto framesDone = report.find("frames_done");
  const std::string done = framesDone != report.end() && framesDone->is_number_unsigned()
                               ? std::to_string(framesDone->get<uint64_t>())
                               : std::string("?");
  const auto inputField = report.find("input");
  const std::string input = inputField != report.end() && inputField->is_string()
                                ? inputField->get<std::string>()
                                : std::string("<sequence>");
  throw Error(folder.string() + ": an incomplete `tvm track` run (" + done + " of " +
              std::to_string(frameCount) +
              " frames tracked; its tracking.json says incomplete); finish it with `tvm track " +
              input + " --resume " + folder.string() + "`");
}

// The index in a tracker file name as a number (-1 when it does not fit one).
long long indexValue(const std::string& trackerName) {
  const std::string index = parseTrackerFileName(trackerName)->index;
  long long value = -1;
  if (std::from_chars(index.data(), index.data() + index.size(), value).ec != std::errc())
    return -1;
  return value;
}

// The number a frame's files carry: the centers files' tracker index when they all follow
// the tracker's naming, else the frame's position.
std::vector<long long> frameNumbers(const std::vector<std::string>& centersNames,
                                    size_t frameCount) {
  std::vector<long long> numbers(frameCount);
  for (size_t i = 0; i < frameCount; ++i)
    numbers[i] = static_cast<long long>(i);
  if (centersNames.size() != frameCount) return numbers;
  for (size_t i = 0; i < frameCount; ++i) {
    const auto name = parseTrackerFileName(centersNames[i]);
    if (!name || name->kind != "res") return numbers;
  }
  for (size_t i = 0; i < frameCount; ++i)
    numbers[i] = indexValue(centersNames[i]);
  return numbers;
}

std::string numbersText(const std::vector<long long>& numbers) {
  std::string out;
  for (size_t i = 0; i < numbers.size() && i < 8; ++i)
    out += (i ? ", " : "") + std::to_string(numbers[i]);
  if (numbers.size() > 8) out += ", … (" + std::to_string(numbers.size()) + " in all)";
  return out;
}

// The transforms file of every frame, in frame order. The reference tracker writes none for
// its first frame (there is no previous frame to move from), so N − 1 files numbered as
// frames 1 … N − 1 are accepted: frame 0's entry is then empty and a warning says so. Any
// other count, or N − 1 files numbered otherwise, is an error naming the folder and the
// frames whose file is missing.
std::vector<std::string> pairTransformsFiles(const fs::path& centersDir,
                                             std::vector<std::string> transformsNames,
                                             const std::vector<std::string>& centersNames,
                                             size_t frameCount,
                                             std::vector<std::string>* warnings) {
  if (transformsNames.empty() || transformsNames.size() == frameCount) return transformsNames;
  const std::string counts = centersDir.string() + ": " + std::to_string(transformsNames.size()) +
                             " transform files for " + std::to_string(frameCount) +
                             " mesh files (expected one per frame, or one per frame after the "
                             "first as the reference tracker writes them)";
  if (transformsNames.size() + 1 != frameCount) throw Error(counts);
  const std::vector<long long> numbers = frameNumbers(centersNames, frameCount);
  std::vector<long long> found, missing;
  for (const std::string& name : transformsNames)
    found.push_back(indexValue(name));
  for (size_t i = 1; i < frameCount; ++i)
    if (std::find(found.begin(), found.end(), numbers[i]) == found.end())
      missing.push_back(numbers[i]);
  if (!missing.empty() || found != std::vector<long long>(numbers.begin() + 1, numbers.end()))
    throw Error(counts + "; none numbered " + numbersText(missing) + " (frames are numbered " +
                numbersText(numbers) + ")");
  if (warnings)
    warnings->push_back(centersDir.string() + ": no transform file for frame 0 (number " +
                        std::to_string(numbers[0]) +
                        "; the reference tracker writes none for its first frame): frame 0's "
                        "transforms are identity");
  transformsNames.insert(transformsNames.begin(), std::string());
  return transformsNames;
}

// Frame 0 without a transforms file (pairTransformsFiles): identity for every center, named
// as the tracker would have named it, so a save writes a complete set of one naming.
void giveFirstFrameIdentityTransforms(Sequence& sequence,
                                      const std::vector<std::string>& centersNames) {
  Frame& first = sequence.frames.front();
  const Frame& second = sequence.frames.at(1);
  first.centerTransforms.emplace(second.centerTransforms->size(), RigidTransform{});
  TrackerFileName name = *parseTrackerFileName(second.transformsFileName);
  const auto centers =
      centersNames.empty() ? std::nullopt : parseTrackerFileName(centersNames.front());
  // Frames are numbered by their position when the centers files do not carry numbers.
  name.index =
      centers && centers->kind == "res" ? centers->index : std::string(name.index.size(), '0');
  first.transformsFileName = formatTrackerFileName(name);
}

// Where a sequence's frames come from: file names in frame order (an empty transforms name:
// that frame has no file).
struct FrameFiles {
  fs::path meshFolder, centersDir;
  std::vector<std::string> meshes, centers, transforms;
};

// One format, one file per frame (an interrupted `tvm track` run says so instead).
CentersFormat checkCentersFiles(const fs::path& folder, const fs::path& centersDir,
                                const std::vector<std::string>& centersNames, size_t frameCount) {
  const auto bins = std::count_if(centersNames.begin(), centersNames.end(), [](const auto& n) {
    return centersFormatOf(n) == CentersFormat::Bin;
  });
  if (bins != 0 && static_cast<size_t>(bins) != centersNames.size())
    throw Error(centersDir.string() + ": both .bin and .xyz centers files (" +
                std::to_string(bins) + " .bin, " + std::to_string(centersNames.size() - bins) +
                " .xyz; expected one format)");
  if (centersNames.size() < frameCount) throwIfInterruptedRun(folder, frameCount);
  if (centersNames.size() != frameCount)
    throw Error(centersDir.string() + ": " + std::to_string(centersNames.size()) +
                " centers files for " + std::to_string(frameCount) +
                " mesh files (expected one per frame)");
  return bins != 0 ? CentersFormat::Bin : CentersFormat::Xyz;
}

// Frame i's mesh, centers and transforms; errors name the frame.
void readFrame(Frame& frame, const FrameFiles& files, size_t i) {
  frame.meshFileName = files.meshes[i];
  try {
    MeshWithAttributes mesh = readMeshWithAttributes(files.meshFolder / files.meshes[i]);
    frame.vertices = std::move(mesh.mesh.vertices);
    frame.triangles = std::move(mesh.mesh.triangles);
    frame.surface = std::move(mesh.attributes);
    if (!files.centers.empty()) {
      frame.centersFileName = files.centers[i];
      frame.centers = readCenters(files.centersDir / files.centers[i]);
    }
    if (!files.transforms.empty() && !files.transforms[i].empty()) {
      const fs::path file = files.centersDir / files.transforms[i];
      frame.transformsFileName = files.transforms[i];
      frame.centerTransforms = readTrackerTransforms(file);
      if (frame.centers && frame.centerTransforms->size() != size_t(frame.centers->rows()))
        throw Error(file.string() + ": " + std::to_string(frame.centerTransforms->size()) +
                    " transforms, expected " + std::to_string(frame.centers->rows()) +
                    " (one per center of " + files.centers[i] + ")");
    }
  } catch (const Cancelled&) {
    throw;
  } catch (const Error& e) {
    throw Error("frame " + std::to_string(i) + ": " + e.what());
  }
}

// The same K in every frame as in frame 0.
void checkCenterCounts(const Sequence& sequence, const fs::path& centersDir) {
  if (!sequence.hasCenters()) return;
  const Frame& first = sequence.frames.front();
  const Eigen::Index k = first.centers->rows();
  for (size_t i = 1; i < sequence.frames.size(); ++i) {
    const Frame& frame = sequence.frames[i];
    if (frame.centers->rows() != k)
      throw Error("frame " + std::to_string(i) + ": " +
                  (centersDir / frame.centersFileName).string() + " has " +
                  std::to_string(frame.centers->rows()) + " centers, expected " +
                  std::to_string(k) + " as in frame 0 (" + first.centersFileName + ")");
  }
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
  FrameFiles files;
  const fs::path meshesDir = folder / "meshes";
  sequence.layout = fs::is_directory(meshesDir, ec) ? FolderLayout::Subfolders : FolderLayout::Flat;
  files.meshFolder = sequence.layout == FolderLayout::Subfolders ? meshesDir : folder;
  files.meshes = listFiles(files.meshFolder, [](const fs::path& p) { return isMeshFile(p); });
  if (files.meshes.empty())
    throw Error(files.meshFolder.string() + ": no mesh files (expected *.obj, *.ply or *.off" +
                (sequence.layout == FolderLayout::Flat ? " here or in a meshes/ subfolder)" : ")"));
  const size_t frameCount = files.meshes.size();

  files.centersDir = folder / "centers";
  if (fs::is_directory(files.centersDir, ec)) {
    files.centers = listFiles(files.centersDir, [](const fs::path& p) {
      return centersFormatOf(p) != CentersFormat::None;
    });
    files.transforms = listFiles(files.centersDir, isTransformsFile);
  }
  if (!files.centers.empty())
    sequence.centersFormat = checkCentersFiles(folder, files.centersDir, files.centers, frameCount);
  files.transforms = pairTransformsFiles(files.centersDir, std::move(files.transforms),
                                         files.centers, frameCount, warnings);

  const fs::path settingsFile = folder / "settings.xml";
  if (sequence.layout == FolderLayout::Subfolders || fs::exists(settingsFile, ec)) {
    const SequenceSettings settings = readSettingsXml(settingsFile);
    sequence.fps = settings.fps;
    if (!settings.warning.empty() && warnings) warnings->push_back(settings.warning);
  }

  sequence.frames.resize(frameCount);
  forEachFrameInParallel(
      frameCount, [&](size_t i) { readFrame(sequence.frames[i], files, i); }, progress,
      "loading frames");

  if (!files.transforms.empty() && files.transforms.front().empty())
    giveFirstFrameIdentityTransforms(sequence, files.centers);
  checkCenterCounts(sequence, files.centersDir);
  sequence.validate();
  return sequence;
}

}  // namespace tvm
