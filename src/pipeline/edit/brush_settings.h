#pragma once
// Everything about a stroke except what it does: how it spreads (the brush), how it is
// carried to the other frames, and how the surface follows the centers (the session's
// binding: its weights and neighbours, automatic by default). What the brush dock edits,
// its presets store and the editing model hands to every stroke.
#include "pipeline/edit/brush.h"
#include "pipeline/edit/operation.h"
#include "pipeline/edit/surface_binding.h"

namespace tvm {

struct BrushSettings {
  Brush brush;
  CarrySettings carry;
  BindingSettings surface = automaticSurface();
  static BindingSettings automaticSurface() {
    BindingSettings b;
    b.neighbors = 0;
    return b;
  }
};

}  // namespace tvm
