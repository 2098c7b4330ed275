#pragma once
// Pieces of a frame no real surface has but real scans do (see scan_defects.h), added with
// exact counts per frame:
// - debris: tiny blobs floating near the subject (a jittered icosahedron, about one to two
//   grid spacings across; every other one open, missing the five triangles around one
//   vertex), each its own component, clear of the scene by three grid spacings;
// - non-manifold edges: a flap (one triangle, twice, in both orientations) standing on an
//   edge of the surface, so that edge has four triangles; it adds no boundary and encloses
//   no volume, so inside tests are unaffected;
// - degenerate triangles: an edge split at one of its own ends (the new vertex coincides
//   with it), which leaves the surface as it was but gives each triangle beside the edge a
//   zero-area sliver: two per inner edge, one per boundary edge (an odd count needs a
//   boundary; a closed surface gets one fewer).
#include "pipeline/model/geometry.h"
#include "pipeline/synth/ground_truth.h"
#include "synth/seeded_random.h"

namespace tvm::synth {

void addDebris(Mesh& mesh, int count, const GroundTruth& scene, int frame, float spacing,
               Random& random);
void addNonManifoldEdges(Mesh& mesh, int count, Random& random);
void addDegenerateTriangles(Mesh& mesh, int count, Random& random);

}  // namespace tvm::synth
