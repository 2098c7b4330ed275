#pragma once
// An edit's pass over a frame that has no block layout (frame_binding.h): the vertices bound
// to a moved center, with their entries, found without keeping anything. The frame's
// vertices are counted into cells; a distance bound proves most cells out of every moved
// center's reach (cold), and only the hot cells' vertices are gathered and bound, in tiles.
// Internal to the frame binding.
#include <cstdint>
#include <span>

#include "pipeline/edit/frame_binding.h"

namespace tvm {

// FrameBinding::forEachTouched on a frame without layout: `vertices` (#V × 3) bound by
// `binder` (over the frame's original `centers`). Its scratch lives for the call.
void scanTouched(const Points& vertices, const Points& centers, const VertexBinder& binder,
                 std::span<const char> moved, std::span<const int32_t> movedCenters,
                 const FrameBinding::TouchedVisitor& visit);

}  // namespace tvm
