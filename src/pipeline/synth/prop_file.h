#pragma once
// `<sample>/ground_truth/prop.json`: the prop's shape (a sphere: rest center, radius) and
// its rigid transform (rest → posed) and whether the hand holds it, per frame. Written only
// for samples with a prop; readGroundTruth adds it to the body's ground truth when present.
#include <string>

#include "pipeline/synth/prop.h"

namespace tvm::synth {

// The JSON text (deterministic: fixed key order, shortest decimals of the float values).
std::string formatPropJson(const Prop& prop);
// Throws Error naming the file on malformed JSON.
Prop parsePropJson(const std::string& text, const std::string& fileName);

}  // namespace tvm::synth
