#include "pipeline/synth/json_numbers.h"

#include <charconv>
#include <cstdlib>

#include "pipeline/model/error.h"

namespace tvm::synth {

double decimal(float x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer - 1, x);
  *result.ptr = '\0';
  return std::strtod(buffer, nullptr);
}

nlohmann::json vec(const Eigen::Vector3f& v) {
  return nlohmann::json::array({decimal(v.x()), decimal(v.y()), decimal(v.z())});
}

nlohmann::json transformJson(const RigidTransform& t) {
  nlohmann::json r = nlohmann::json::array();
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k)
      r.push_back(decimal(t.rotation(i, k)));
  return {{"rotation", r}, {"translation", vec(t.translation)}};
}

Eigen::Vector3f readVec(const nlohmann::json& j) {
  if (!j.is_array() || j.size() != 3) throw Error("expected an array of 3 numbers");
  return Eigen::Vector3f(j[0].get<float>(), j[1].get<float>(), j[2].get<float>());
}

RigidTransform readTransform(const nlohmann::json& j) {
  RigidTransform t;
  const nlohmann::json& r = j.at("rotation");
  if (!r.is_array() || r.size() != 9) throw Error("expected 9 rotation entries");
  for (int i = 0; i < 9; ++i)
    t.rotation(i / 3, i % 3) = r[i].get<float>();
  t.translation = readVec(j.at("translation"));
  return t;
}

}  // namespace tvm::synth
