#pragma once
// `tvm synth --capture`: the defects of a real scanner's capture, in amounts measured on one
// (a basketball player, ~20.6–21k vertices per frame: 17–34 components, 1.7–2.6k boundary
// edges, up to 3 non-manifold edges, up to 16 degenerate triangles), for judging tracking on
// generated data that has them and ground truth too. The cut amounts are lengths, so at
// other vertex counts the boundary scales like a real scan's would (with √vertices).
#include "synth/humanoid_generator.h"

namespace tvm::synth {

// `options` with every capture defect and the ball turned on (the rest kept).
SynthOptions withCapture(SynthOptions options);

}  // namespace tvm::synth
