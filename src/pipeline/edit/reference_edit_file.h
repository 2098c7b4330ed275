#pragma once
// The reference editor's edit files: indices.txt (one constrained center id per line) and
// transformations.txt (one unit dual quaternion per center, "rx;ry;rz;rw;dx;dy;dz;dw", dual =
// ½ t r). Listed centers with the identity are fixed anchors, the others effectors.
#include <filesystem>

#include "pipeline/edit/operation.h"

namespace tvm {

// Throws Error naming the file and line when a line does not parse, an index is out of
// range, or the transformations do not have one line per center (`centers` = K).
RigidPerCenter readReferenceEdit(const std::filesystem::path& indices,
                                 const std::filesystem::path& transformations, int centers);

}  // namespace tvm
