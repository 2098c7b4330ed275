#pragma once
// A stroke's mirror image across a plane: the same edit made on the other side, to the
// mirrored centers (center i ↦ the center nearest i's reflection in the stroke's frame,
// mirror_plane.h). Points and translations are reflected; a rotation R becomes S R S (S the
// reflection), i.e. the reflected axis turned the other way; the paint is mirrored the same way
// (center j takes its mirror's), and a center stays locked when it or its mirror is.
#include "pipeline/edit/operation.h"

namespace tvm {

// `centers`: the stroke frame's current positions. The result has no mirror of its own.
Stroke mirroredStroke(const Stroke& stroke, const Points& centers, const MirrorPlane& plane);

}  // namespace tvm
