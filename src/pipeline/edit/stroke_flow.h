#pragma once
// One frame of a guided stroke: anchored at a surface point (surface_anchor.h) and/or kept
// from folding the surface (fold_guard.h). The frame's motion is applied as a flow of
// planned steps; each step spreads the brush from where its origins have got to, raises the
// weights so the anchor follows, and moves every center by its weight's share of the step.
#include <Eigen/Geometry>
#include <optional>
#include <span>
#include <vector>

#include "pipeline/edit/brush.h"
#include "pipeline/edit/edit_step.h"
#include "pipeline/edit/operation.h"
#include "pipeline/edit/surface_binding.h"

namespace tvm {

struct FlowFrame {
  Points positions;                            // the frame's centers before the stroke
  std::vector<Eigen::Quaternionf> rotations;   // their rotations before the stroke
  LocalMotion motion;                          // the stroke's motion in this frame
  std::vector<int32_t> effectors;              // brush origins that are centers
  bool pivotIsEffector = false;                // the pivot is where effectors[0] is
  std::optional<Eigen::Vector3f> fixedOrigin;  // a pivot point, also a brush origin
  std::optional<Eigen::Vector3f> anchor;       // the surface point (replaces the origins)
  float window = 1;                            // the time window's and amount's factor
};

struct FlowResult {
  Points positions;                           // after the stroke
  std::vector<Eigen::Quaternionf> rotations;  // after (unchanged for translations)
  std::vector<char> touched;                  // centers some step moved
  StrokeReport report;
};

// `affinity`: as for spreadWeights; `binding`: the session's, for the anchor.
FlowResult flowFrame(const FlowFrame& frame, const Brush& brush, std::span<const float> affinity,
                     const BindingSettings& binding);

}  // namespace tvm
