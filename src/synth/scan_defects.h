#pragma once
// Imperfections real scans have, applied to a generated frame: the soles cut away where the
// feet meet the floor, small holes, and noise along the normals. Seeded per frame, so the
// same seed gives the same defects.
#include <cstdint>

#include "pipeline/model/geometry.h"

namespace tvm::synth {

struct ScanDefects {
  bool openFloor = false;
  float floorHeight = 0.01f;  // triangles whose centroid is below this are removed
  int holes = 0;              // patches removed per frame
  float holeRadius = 0.03f;   // Euclidean radius of a patch (it stays one connected piece)
  float noise = 0.f;          // standard deviation of the offset along the normal
};

// Applies the defects to `mesh` in place (vertices no triangle uses are dropped).
void applyScanDefects(Mesh& mesh, const ScanDefects& defects, uint64_t seed);

// A well-mixed 64-bit hash (splitmix64), for deriving per-frame seeds.
uint64_t mixSeed(uint64_t x);

}  // namespace tvm::synth
