#pragma once
// `<sample>/ground_truth/bones.json`: the skeleton (bone names, parents, rest joints) and
// every frame's bone transforms (rotation row-major 3×3 + translation, rest → posed), so a
// test or a later tool can rebuild the GroundTruth of a generated sample and map points.
#include <filesystem>
#include <string>

#include "pipeline/synth/ground_truth.h"

namespace tvm::synth {

// The JSON text (deterministic: fixed key order, shortest decimals of the float values).
std::string formatBonesJson(const GroundTruth& truth);
// Throws Error naming the file on malformed JSON or a skeleton other than the standard
// humanoid's.
GroundTruth parseBonesJson(const std::string& text, const std::string& fileName);
// Reads `<sampleFolder>/ground_truth/bones.json`, and `prop.json` beside it when present.
GroundTruth readGroundTruth(const std::filesystem::path& sampleFolder);

}  // namespace tvm::synth
