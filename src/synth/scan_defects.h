#pragma once
// Imperfections real scans have, applied to a generated frame. Cuts: the soles where the feet
// meet the floor, a cap off the top of the head (the blind spot of a rig whose cameras stand
// around the subject), surface that faces another part too closely for a camera to see
// (armpits, between the legs, where the ball meets the hand) and small holes; then noise
// along the normals; then pieces no real surface has (scan_artifacts.h): floating debris,
// non-manifold edges and degenerate triangles. Seeded per frame, so the same seed gives the
// same defects; every amount is exact per frame except what the cuts remove, which follows
// the pose.
#include <cstdint>

#include "pipeline/model/geometry.h"
#include "pipeline/synth/ground_truth.h"
#include "synth/seeded_random.h"

namespace tvm::synth {

struct ScanDefects {
  bool openFloor = false;
  float floorHeight = 0.01f;  // triangles whose centroid is below this are removed
  float headCap = 0.f;        // depth of the cap cut off the top of the head (0: none)
  // Reach of the visibility test (0: none): a triangle is removed when, somewhere along its
  // normal within this distance, the scene is closer than half the way out.
  float occlusion = 0.f;
  int holes = 0;                // patches removed per frame
  float holeRadius = 0.03f;     // Euclidean radius of a patch (it stays one connected piece)
  float noise = 0.f;            // standard deviation of the offset along the normal
  int debris = 0;               // floating blobs per frame, closed or open
  int nonManifoldEdges = 0;     // per frame
  int degenerateTriangles = 0;  // per frame (zero area)
};

// Applies the defects to `mesh`, frame `frame` of `scene`, in place (vertices no triangle
// uses are dropped). `spacing` is the grid spacing the frame was made with (it sizes the
// debris).
void applyScanDefects(Mesh& mesh, const ScanDefects& defects, const GroundTruth& scene, int frame,
                      float spacing, uint64_t seed);

}  // namespace tvm::synth
