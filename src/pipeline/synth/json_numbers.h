#pragma once
// Numbers and transforms in the ground-truth JSON files, written so a person reads "0.3"
// for 0.3f and reading the text back as float gives the same bits.
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "pipeline/model/geometry.h"

namespace tvm::synth {

// The double whose shortest text is the float's shortest text.
double decimal(float x);
nlohmann::json vec(const Eigen::Vector3f& v);
// {"rotation": 9 numbers row-major, "translation": 3 numbers}.
nlohmann::json transformJson(const RigidTransform& t);

// Throw Error (without a file name: the caller adds it) on the wrong shape.
Eigen::Vector3f readVec(const nlohmann::json& j);
RigidTransform readTransform(const nlohmann::json& j);

}  // namespace tvm::synth
