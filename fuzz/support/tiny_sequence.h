#pragma once
// A tracked sequence small enough to edit thousands of times a second: 3 frames of an
// octahedron-like closed mesh (a subdivided one, 18 vertices) with 10 centers inside, moving
// rigidly. Replaying a fuzzed edit log or mask on it exercises the values a file can hold
// (centers, frames, counts, radii) against a real EditSession.
#include "pipeline/model/sequence.h"

namespace tvm::fuzz {

const Sequence& tinySequence();

}  // namespace tvm::fuzz
