#include "pipeline/edit/document_files.h"

#include <fstream>
#include <iterator>
#include <system_error>

#include "pipeline/formats/atomic_file.h"
#include "pipeline/formats/hidden_temporaries.h"
#include "pipeline/formats/json_integer.h"
#include "pipeline/model/error.h"

namespace tvm {

using nlohmann::json;

namespace {

void writeJson(const std::filesystem::path& file, const json& j) {
  std::error_code error;
  std::filesystem::create_directories(file.parent_path(), error);
  // A write killed before its rename left its temporary here; nothing else would remove it.
  removeStaleTemporaries(file.parent_path());
  // One space of indent: readable, and a long mask stays small.
  writeFileAtomically(file, j.dump(1));
}

// The JSON in `file` when it reads and names `folder` (the file name only hints at it).
std::optional<json> readJsonOf(const std::filesystem::path& file,
                               const std::filesystem::path& folder) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  json j = json::parse(bytes, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;  // torn or foreign
  const auto owner = j.find("input_folder");
  if (owner == j.end() || !owner->is_string() || owner->get<std::string>() != folderKey(folder))
    return std::nullopt;
  return j;
}

}  // namespace

std::string folderKey(const std::filesystem::path& folder) {
  std::error_code error;
  std::filesystem::path absolute = std::filesystem::absolute(folder, error);
  if (error) absolute = folder;
  std::string key = absolute.lexically_normal().string();
  while (key.size() > 1 && key.back() == '/')
    key.pop_back();
  return key;
}

void writeAutosave(const std::filesystem::path& file, const std::filesystem::path& folder,
                   const EditLog& log) {
  json j = toJson(log);
  j["input_folder"] = folderKey(folder);
  writeJson(file, j);
}

std::optional<EditLog> readAutosave(const std::filesystem::path& file,
                                    const std::filesystem::path& folder) {
  const std::optional<json> j = readJsonOf(file, folder);
  if (!j) return std::nullopt;
  try {
    return editLogFromJson(*j);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

void writeMaskFile(const std::filesystem::path& file, const std::filesystem::path& folder,
                   const PaintMask& mask) {
  if (mask.empty()) {
    std::error_code error;
    std::filesystem::remove(file, error);
    return;
  }
  json j;
  j["input_folder"] = folderKey(folder);
  // Floats widen to doubles exactly and print with 17 digits: they read back bit for bit.
  j["paint"] = mask.weights;
  j["locked"] = mask.locked;
  writeJson(file, j);
}

std::optional<PaintMask> readMaskFile(const std::filesystem::path& file,
                                      const std::filesystem::path& folder, int centers) {
  const std::optional<json> j = readJsonOf(file, folder);
  if (!j) return std::nullopt;
  try {
    PaintMask mask;
    mask.weights = j->at("paint").get<std::vector<float>>();
    mask.locked = jsonIntegers<int32_t>(j->at("locked"), "locked");  // range-checked
    validateMask(mask, centers);  // a mask of other centers is not this sequence's
    return mask;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace tvm
