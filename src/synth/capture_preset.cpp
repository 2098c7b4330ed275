#include "synth/capture_preset.h"

namespace tvm::synth {

SynthOptions withCapture(SynthOptions o) {
  ScanDefects& d = o.defects;
  d.openFloor = true;
  d.floorHeight = 0.03f;
  d.headCap = 0.06f;
  d.occlusion = 0.07f;
  d.holes = 30;
  d.noise = 0.001f;
  d.debris = 20;
  d.nonManifoldEdges = 3;
  d.degenerateTriangles = 12;
  o.ball = true;
  return o;
}

}  // namespace tvm::synth
