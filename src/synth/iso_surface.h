#pragma once
// One frame's surface: the posed body's signed distance sampled on a regular grid and
// iso-surfaced at 0 with VTK's flying edges. The grid lies on the lattice h·ℤ³ whatever the
// pose, so every frame is sampled alike and only the pose changes the triangles.
#include "pipeline/model/geometry.h"
#include "pipeline/synth/humanoid.h"

namespace tvm::synth {

// Triangles are oriented outwards; no vertex sits exactly on a grid node.
Mesh isoSurface(const PosedHumanoid& body, float spacing);

}  // namespace tvm::synth
