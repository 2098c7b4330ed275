#pragma once
// A file's normals after an edit moved some of its vertices. Every corner of a moved vertex
// (one whose coordinates changed in any bit) gets an area-weighted normal of the moved
// surface — the sum of its triangles' unnormalized cross products, normalized — computed per
// (vertex, original normal) pair, so a vertex whose corners had different normals (a hard
// edge, a smoothing-group border) keeps that split and only its own corners are averaged.
// Corners of unmoved vertices keep their normal bit for bit. When the file's normals point
// against its triangles' winding (judged on the unmoved surface, per pair), the new one
// does too. A normal that only moved corners used is overwritten where it is, so a file with
// one normal per vertex keeps that layout; a normal shared with unmoved corners stays, and
// the moved corners get a new one appended; corners that shared a normal and get the same
// new one within float noise (1e-6: a flat-shaded face moved rigidly) share it still.
#include <memory>

#include "pipeline/model/geometry.h"
#include "pipeline/model/surface_attributes.h"

namespace tvm {

// `before` and `after` are the frame's vertices (#V × 3 each) under the same `triangles`.
// Returns `attributes` itself when it has no normals or no vertex moved, else a new copy.
std::shared_ptr<const SurfaceAttributes> withMovedNormals(
    std::shared_ptr<const SurfaceAttributes> attributes, const Points& before, const Points& after,
    const Triangles& triangles);

}  // namespace tvm
