#pragma once
// `tvm synth`: a sample TVM sequence of the humanoid playing a clip, every frame
// iso-surfaced on its own (so vertex counts and connectivity differ between frames), with
// ground truth: the bone transforms per frame and, on request, perfectly tracked centers.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "pipeline/model/geometry.h"
#include "pipeline/model/progress.h"
#include "pipeline/synth/ball_motion.h"
#include "pipeline/synth/clips.h"
#include "pipeline/synth/ground_truth.h"
#include "synth/scan_defects.h"

namespace tvm::synth {

struct SynthOptions {
  Clip clip = Clip::Walk;
  int frames = 120;
  double fps = 30.0;
  int vertices = 10000;  // approximate vertices per frame (sets the grid spacing)
  int centers = 0;       // K tracked centers, 0 for none
  uint64_t seed = 1;
  ScanDefects defects;  // holeRadius is replaced by 2 grid spacings
  bool ball = false;    // a ball a hand drops and catches again (BallMotion)
  BallMotion ballMotion;
};

struct SynthSample {
  SynthOptions options;
  float spacing = 0;  // the grid spacing of every frame
  std::shared_ptr<const GroundTruth> truth;
  std::vector<Mesh> meshes;
  Points restCenters;           // K × 3, empty without centers
  std::vector<Points> centers;  // per frame, empty without centers
};

// Throws Error on options out of range; Cancelled when `progress` returns false.
SynthSample synthesize(const SynthOptions& options, const Progress& progress = {});

// The grid spacing that gives about `vertices` vertices per frame of `clip` (measured on
// the first frame).
float spacingForVertices(const GroundTruth& truth, int vertices);

// Writes the sample in the published layout: meshes/mesh_0000.obj…, centers/mesh_0000.bin…
// (with centers), settings.xml, ground_truth/bones.json, ground_truth/prop.json (with the
// ball) and ground_truth/synth.json. The
// files depend on nothing but the sample. Written into a temporary folder beside `target`
// and renamed; refuses an existing `target` unless `force` (then it is replaced).
void writeSample(const SynthSample& sample, const std::filesystem::path& target, bool force,
                 const Progress& progress = {});

// Throws Error when `target` exists and `force` is off, or its parent folder is missing
// (checked before the work starts).
void checkTarget(const std::filesystem::path& target, bool force);

}  // namespace tvm::synth
