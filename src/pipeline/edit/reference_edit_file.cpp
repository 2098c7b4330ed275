#include "pipeline/edit/reference_edit_file.h"

#include <charconv>
#include <fstream>
#include <string>
#include <vector>

#include "pipeline/model/error.h"

namespace tvm {
namespace {

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

std::ifstream open(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error("cannot read '" + file.string() + "'");
  return in;
}

std::string where(const std::filesystem::path& file, int line) {
  return "'" + file.string() + "' line " + std::to_string(line) + ": ";
}

}  // namespace

RigidPerCenter readReferenceEdit(const std::filesystem::path& indices,
                                 const std::filesystem::path& transformations, int centers) {
  std::vector<DualQuaternion> all;
  {
    std::ifstream in = open(transformations);
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
      ++number;
      const std::string t = trim(line);
      if (t.empty()) continue;
      float v[8];
      size_t pos = 0;
      for (int i = 0; i < 8; ++i) {
        const size_t end = i < 7 ? t.find(';', pos) : t.size();
        if (end == std::string::npos)
          throw Error(where(transformations, number) + "expected 8 numbers separated by ';'");
        const std::string field = trim(t.substr(pos, end - pos));
        try {
          size_t used = 0;
          v[i] = std::stof(field, &used);
          if (used != field.size()) throw std::invalid_argument(field);
        } catch (const std::exception&) {
          throw Error(where(transformations, number) + "'" + field + "' is not a number");
        }
        pos = end + 1;
      }
      DualQuaternion q;
      q.real = Eigen::Quaternionf(v[3], v[0], v[1], v[2]);
      q.dual = Eigen::Quaternionf(v[7], v[4], v[5], v[6]);
      if (!(q.real.norm() > 0.5f))
        throw Error(where(transformations, number) + "the rotation part is not a unit quaternion");
      all.push_back(q);
    }
  }
  if (static_cast<int>(all.size()) != centers)
    throw Error("'" + transformations.string() + "' has " + std::to_string(all.size()) +
                " transformations, expected one per center (" + std::to_string(centers) + ")");
  RigidPerCenter op;
  std::ifstream in = open(indices);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = trim(line);
    if (t.empty()) continue;
    int index = -1;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), index);
    if (ec != std::errc() || end != t.data() + t.size())
      throw Error(where(indices, number) + "'" + t + "' is not a center index");
    if (index < 0 || index >= centers)
      throw Error(where(indices, number) + "center " + t + " out of range (0.." +
                  std::to_string(centers - 1) + ")");
    op.centers.push_back(index);
    op.motions.push_back(all[index]);
  }
  if (op.centers.empty()) throw Error("'" + indices.string() + "' lists no centers");
  return op;
}

}  // namespace tvm
