#include "pipeline/synth/ground_truth_file.h"

#include <charconv>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pipeline/model/error.h"

namespace tvm::synth {

namespace {

// The double whose shortest text is the float's shortest text, so the JSON shows "0.3" for
// 0.3f and reading it back as float gives the same bits.
double decimal(float x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  *result.ptr = '\0';
  return std::strtod(buffer, nullptr);
}

nlohmann::json vec(const Eigen::Vector3f& v) {
  return nlohmann::json::array({decimal(v.x()), decimal(v.y()), decimal(v.z())});
}

Eigen::Vector3f readVec(const nlohmann::json& j) {
  if (!j.is_array() || j.size() != 3) throw Error("expected an array of 3 numbers");
  return Eigen::Vector3f(j[0].get<float>(), j[1].get<float>(), j[2].get<float>());
}

}  // namespace

std::string formatBonesJson(const GroundTruth& truth) {
  const Skeleton& s = truth.body().skeleton();
  nlohmann::json bones = nlohmann::json::array();
  for (const Bone& b : s.bones())
    bones.push_back(
        {{"name", b.name}, {"parent", b.parent}, {"joint", vec(b.joint)}, {"tail", vec(b.tail)}});
  nlohmann::json frames = nlohmann::json::array();
  for (int f = 0; f < truth.frameCount(); ++f) {
    nlohmann::json frame = nlohmann::json::array();
    for (const RigidTransform& t : truth.pose(f)) {
      nlohmann::json r = nlohmann::json::array();
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k)
          r.push_back(decimal(t.rotation(i, k)));
      frame.push_back({{"rotation", r}, {"translation", vec(t.translation)}});
    }
    frames.push_back(frame);
  }
  const nlohmann::json doc = {
      {"format", "tvm-synth-bones"},
      {"version", 1},
      {"convention",
       "per frame and bone: p_posed = rotation (row-major 3x3) * p_rest + translation"},
      {"bones", bones},
      {"frames", frames}};
  return doc.dump(1) + "\n";
}

GroundTruth parseBonesJson(const std::string& text, const std::string& fileName) {
  try {
    const nlohmann::json doc = nlohmann::json::parse(text);
    if (doc.value("format", "") != "tvm-synth-bones")
      throw Error("expected \"format\": \"tvm-synth-bones\"");
    auto body = std::make_shared<const Humanoid>();
    const Skeleton& s = body->skeleton();
    const nlohmann::json& bones = doc.at("bones");
    if (!bones.is_array() || int(bones.size()) != s.boneCount())
      throw Error("expected " + std::to_string(s.boneCount()) + " bones");
    for (int b = 0; b < s.boneCount(); ++b)
      if (bones[b].at("name").get<std::string>() != s.bone(b).name ||
          bones[b].at("parent").get<int>() != s.bone(b).parent)
        throw Error("bone " + std::to_string(b) + " is not the standard humanoid's '" +
                    s.bone(b).name + "'");
    std::vector<Pose> poses;
    for (const nlohmann::json& frame : doc.at("frames")) {
      if (!frame.is_array() || int(frame.size()) != s.boneCount())
        throw Error("frame " + std::to_string(poses.size()) + ": expected " +
                    std::to_string(s.boneCount()) + " transforms");
      Pose pose(s.boneCount());
      for (int b = 0; b < s.boneCount(); ++b) {
        const nlohmann::json& r = frame[b].at("rotation");
        if (!r.is_array() || r.size() != 9) throw Error("expected 9 rotation entries");
        for (int i = 0; i < 9; ++i)
          pose[b].rotation(i / 3, i % 3) = r[i].get<float>();
        pose[b].translation = readVec(frame[b].at("translation"));
      }
      poses.push_back(std::move(pose));
    }
    return GroundTruth(std::move(body), std::move(poses));
  } catch (const nlohmann::json::exception& e) {
    throw Error(fileName + ": " + e.what());
  } catch (const Error& e) {
    throw Error(fileName + ": " + e.what());
  }
}

GroundTruth readGroundTruth(const std::filesystem::path& sampleFolder) {
  const std::filesystem::path file = sampleFolder / "ground_truth" / "bones.json";
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot open (expected a sample made by tvm synth)");
  std::ostringstream text;
  text << in.rdbuf();
  return parseBonesJson(text.str(), file.string());
}

}  // namespace tvm::synth
