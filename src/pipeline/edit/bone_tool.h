#pragma once
// The bone tool (BoneRotate, operation.h): which centers a bone moves and how much of its
// turn each gets, how the bone's axis is carried to the other frames, and one frame's turn.
#include <span>
#include <vector>

#include "pipeline/edit/carry.h"
#include "pipeline/edit/stroke_flow.h"

namespace tvm {

// Each center's share of the turn in [0, 1] (× the brush strength; 0 for locked centers):
// the listed centers 1; else how rigidly it moves with the far center over the sequence,
// exp(−(Δ_j / s)²) with Δ_j how much its distance to the far center changes over the frames
// and s the mean center spacing (a forearm keeps its distance to the hand while the elbow
// bends, the upper arm does not); else the paint. Throws Error when the bone has none.
std::vector<float> boneAssignment(const BoneRotate& bone, const Brush& brush,
                                  const CenterPositions& positions, int frames, int centers,
                                  double spacing);

// The assigned center nearest `from` (the axis's first point): it stands for the bone where
// a stroke needs one center (0 when none is assigned).
int boneEffector(std::span<const float> assignment, const Points& centers,
                 const Eigen::Vector3f& from);

// A_g for every frame: the weighted Kabsch fit (weights: the assignment) of the assigned
// centers from `frame` to g, so the axis moves as the bone's own centers do.
std::vector<RigidTransform> boneCarry(const CenterPositions& positions, int frames, int centers,
                                      int frame, std::span<const float> assignment);

// One frame: center j turns by assignment_j · window · angle about the carried axis.
FlowResult boneFrame(const Points& positions, const std::vector<Eigen::Quaternionf>& rotations,
                     const BoneRotate& bone, const RigidTransform& carry,
                     std::span<const float> assignment, float window);

}  // namespace tvm
