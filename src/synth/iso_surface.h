#pragma once
// One frame's surface: the scene's signed distance (the posed body, and the prop when there
// is one: their union, so parts that touch merge) sampled on a regular grid and
// iso-surfaced at 0 with VTK's flying edges. The grid lies on the lattice h·ℤ³ whatever the
// pose, so every frame is sampled alike and only the pose changes the triangles.
#include "pipeline/model/geometry.h"
#include "pipeline/synth/ground_truth.h"

namespace tvm::synth {

// Triangles are oriented outwards; no vertex sits exactly on a grid node.
Mesh isoSurface(const GroundTruth& scene, int frame, float spacing);

}  // namespace tvm::synth
