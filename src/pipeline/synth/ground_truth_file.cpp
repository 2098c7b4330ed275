#include "pipeline/synth/ground_truth_file.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pipeline/formats/json_integer.h"
#include "pipeline/model/error.h"
#include "pipeline/synth/json_numbers.h"
#include "pipeline/synth/prop_file.h"

namespace tvm::synth {

std::string formatBonesJson(const GroundTruth& truth) {
  const Skeleton& s = truth.body().skeleton();
  nlohmann::json bones = nlohmann::json::array();
  for (const Bone& b : s.bones())
    bones.push_back(
        {{"name", b.name}, {"parent", b.parent}, {"joint", vec(b.joint)}, {"tail", vec(b.tail)}});
  nlohmann::json frames = nlohmann::json::array();
  for (int f = 0; f < truth.frameCount(); ++f) {
    nlohmann::json frame = nlohmann::json::array();
    for (const RigidTransform& t : truth.pose(f))
      frame.push_back(transformJson(t));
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
          jsonInteger<int>(bones[b].at("parent"), "parent") != s.bone(b).parent)
        throw Error("bone " + std::to_string(b) + " is not the standard humanoid's '" +
                    s.bone(b).name + "'");
    std::vector<Pose> poses;
    for (const nlohmann::json& frame : doc.at("frames")) {
      if (!frame.is_array() || int(frame.size()) != s.boneCount())
        throw Error("frame " + std::to_string(poses.size()) + ": expected " +
                    std::to_string(s.boneCount()) + " transforms");
      Pose pose(s.boneCount());
      for (int b = 0; b < s.boneCount(); ++b)
        pose[b] = readTransform(frame[b]);
      poses.push_back(std::move(pose));
    }
    return GroundTruth(std::move(body), std::move(poses));
  } catch (const nlohmann::json::exception& e) {
    throw Error(fileName + ": " + e.what());
  } catch (const Error& e) {
    throw Error(fileName + ": " + e.what());
  }
}

namespace {

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot open (expected a sample made by tvm synth)");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

GroundTruth readGroundTruth(const std::filesystem::path& sampleFolder) {
  const std::filesystem::path bones = sampleFolder / "ground_truth" / "bones.json";
  GroundTruth body = parseBonesJson(readText(bones), bones.string());
  const std::filesystem::path propFile = sampleFolder / "ground_truth" / "prop.json";
  if (!std::filesystem::exists(propFile)) return body;
  Prop prop = parsePropJson(readText(propFile), propFile.string());
  if (prop.frameCount() != body.frameCount())
    throw Error(propFile.string() + ": expected " + std::to_string(body.frameCount()) +
                " frames (as bones.json), found " + std::to_string(prop.frameCount()));
  std::vector<Pose> poses;
  for (int f = 0; f < body.frameCount(); ++f)
    poses.push_back(body.pose(f));
  return GroundTruth(std::make_shared<const Humanoid>(), std::move(poses), std::move(prop));
}

}  // namespace tvm::synth
