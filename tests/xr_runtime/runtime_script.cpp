#include "runtime_script.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tvm::xrtest {

namespace {

template <typename T>
const T* keyed(const std::vector<std::pair<int, T>>* keys, int frame) {
  const T* found = nullptr;
  if (!keys) return found;
  for (const auto& [from, value] : *keys)
    if (from <= frame) found = &value;
  return found;
}

}  // namespace

ScriptPose Script::pose(const std::string& name, int frame) const {
  const auto it = poses.find(name);
  const ScriptPose* p = keyed(it == poses.end() ? nullptr : &it->second, frame);
  if (p) return *p;
  ScriptPose standing;
  if (name == "head") standing.position = {0, 1.6f, 0};
  return standing;
}

Eigen::Vector2f Script::input(const std::string& name, int frame) const {
  const auto it = inputs.find(name);
  const Eigen::Vector2f* v = keyed(it == inputs.end() ? nullptr : &it->second, frame);
  return v ? *v : Eigen::Vector2f::Zero();
}

Script readScript() {
  Script script;
  const char* path = std::getenv("TVM_XR_TEST_SCRIPT");
  if (!path || !*path) return script;
  std::ifstream in(path);
  if (!in) throw std::runtime_error(std::string("test runtime: cannot read ") + path);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream s(line.substr(0, line.find('#')));
    std::string command;
    if (!(s >> command)) continue;
    bool ok = true;
    if (command == "resolution") {
      ok = static_cast<bool>(s >> script.width >> script.height);
    } else if (command == "eye_distance") {
      ok = static_cast<bool>(s >> script.eyeDistance);
    } else if (command == "fov") {
      int eye = 0;
      XrFovf f{};
      ok = (s >> eye >> f.angleLeft >> f.angleRight >> f.angleUp >> f.angleDown) && eye >= 0 &&
           eye < 2;
      if (ok) script.fov[eye] = f;
    } else if (command == "pose") {
      std::string name;
      int frame = 0;
      float p[3], q[4];
      ok = static_cast<bool>(s >> name >> frame >> p[0] >> p[1] >> p[2] >> q[0] >> q[1] >> q[2] >>
                             q[3]);
      ScriptPose pose;
      pose.position = {p[0], p[1], p[2]};
      pose.orientation = Eigen::Quaternionf(q[3], q[0], q[1], q[2]).normalized();
      if (ok) script.poses[name].push_back({frame, pose});
    } else if (command == "input") {
      std::string name;
      int frame = 0;
      Eigen::Vector2f v = Eigen::Vector2f::Zero();
      ok = static_cast<bool>(s >> name >> frame >> v.x());
      s >> v.y();
      if (ok) script.inputs[name].push_back({frame, v});
    } else if (command == "profile") {
      std::string name;
      ok = static_cast<bool>(s >> name);
      script.profile = "/interaction_profiles/" + name;
    } else if (command == "exit") {
      ok = static_cast<bool>(s >> script.exitAt);
    } else if (command == "lose") {
      ok = static_cast<bool>(s >> script.loseAt);
    } else {
      ok = false;
    }
    if (!ok)
      throw std::runtime_error(std::string("test runtime: ") + path + ":" + std::to_string(number) +
                               ": cannot read '" + line + "'");
  }
  return script;
}

}  // namespace tvm::xrtest
