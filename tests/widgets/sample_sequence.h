#pragma once
// Small synthetic sequences for the viewer tests: a UV sphere per frame, translated by a
// fixed step each frame, with centers on a smaller concentric sphere.
#include <Eigen/Core>
#include <filesystem>

#include "pipeline/model/sequence.h"

namespace tvm::test {

struct SphereSequenceOptions {
  int frames = 4;
  int rings = 16;     // latitude bands
  int segments = 24;  // longitude segments
  int centers = 12;   // 0: no centers
  float radius = 1.0f;
  Eigen::Vector3f step{0.4f, 0.0f, 0.0f};  // translation from one frame to the next
};

Sequence makeSphereSequence(const SphereSequenceOptions& options);

// Writes the sequence in the published layout (meshes/*.obj, centers/*.xyz) into a new
// folder `folder` (which must not exist yet).
void writeSequenceFolder(const Sequence& sequence, const std::filesystem::path& folder);

}  // namespace tvm::test
