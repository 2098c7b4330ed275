#pragma once
// The settings that shape an editing session's results (recorded in every edit log, so a
// replay with them is bit-identical): how vertices bind to centers, how center motions
// blend, the trajectory affinity, and the undo memory cap of the document around it.
#include <cstddef>

#include "pipeline/edit/affinity.h"
#include "pipeline/edit/surface_binding.h"
#include "pipeline/edit/surface_deformer.h"

namespace tvm {

struct SessionSettings {
  BindingSettings binding;
  Blending blending = Blending::Linear;
  AffinitySettings affinity;
  size_t historyBytes = size_t{256} << 20;  // undo memory cap; oldest steps dropped beyond
};

}  // namespace tvm
