#include "pipeline/synth/prop_file.h"

#include <nlohmann/json.hpp>

#include "pipeline/model/error.h"
#include "pipeline/synth/json_numbers.h"

namespace tvm::synth {

std::string formatPropJson(const Prop& prop) {
  nlohmann::json frames = nlohmann::json::array();
  for (int f = 0; f < prop.frameCount(); ++f) {
    nlohmann::json frame = transformJson(prop.poses[f]);
    frame["held"] = bool(prop.held[f]);
    frames.push_back(frame);
  }
  const nlohmann::json doc = {
      {"format", "tvm-synth-prop"},
      {"version", 1},
      {"shape",
       {{"kind", "sphere"}, {"center", vec(prop.restCenter)}, {"radius", decimal(prop.radius)}}},
      {"convention",
       "per frame: p_posed = rotation (row-major 3x3) * p_rest + translation; held: the hand "
       "holds it; a point belongs to the prop where its signed distance to the sphere is "
       "below the body's"},
      {"hand", prop.hand},
      {"frames", frames}};
  return doc.dump(1) + "\n";
}

Prop parsePropJson(const std::string& text, const std::string& fileName) {
  try {
    const nlohmann::json doc = nlohmann::json::parse(text);
    if (doc.value("format", "") != "tvm-synth-prop")
      throw Error("expected \"format\": \"tvm-synth-prop\"");
    const nlohmann::json& shape = doc.at("shape");
    if (shape.at("kind") != "sphere") throw Error("expected a sphere prop");
    Prop prop;
    prop.restCenter = readVec(shape.at("center"));
    prop.radius = shape.at("radius").get<float>();
    prop.hand = doc.at("hand").get<std::string>();
    if (!(prop.radius > 0)) throw Error("expected a positive radius");
    for (const nlohmann::json& frame : doc.at("frames")) {
      prop.poses.push_back(readTransform(frame));
      prop.held.push_back(frame.at("held").get<bool>());
    }
    return prop;
  } catch (const nlohmann::json::exception& e) {
    throw Error(fileName + ": " + e.what());
  } catch (const Error& e) {
    throw Error(fileName + ": " + e.what());
  }
}

}  // namespace tvm::synth
