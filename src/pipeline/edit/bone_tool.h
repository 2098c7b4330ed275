#pragma once
// The bone tool (BoneRotate, operation.h): which centers a bone moves and how much of its
// turn each gets, how the bone's axis is carried to the other frames, and one frame's turn.
#include <span>
#include <vector>

#include "pipeline/edit/carry.h"
#include "pipeline/edit/stroke_flow.h"

namespace tvm {

// Each center's share of the turn in [0, 1] (× the brush strength; 0 for locked centers):
// the listed centers 1; else the affinity to the far center (`farAffinity`, its row); else
// the paint. Throws Error when the bone has none of them or an index is out of range.
std::vector<float> boneAssignment(const BoneRotate& bone, const Brush& brush,
                                  std::span<const float> farAffinity, int centers);

// A_g for every frame: the weighted Kabsch fit (weights: the assignment) of the assigned
// centers from `frame` to g, so the axis moves as the bone's own centers do.
std::vector<RigidTransform> boneCarry(const CenterPositions& positions, int frames, int centers,
                                      int frame, std::span<const float> assignment);

// One frame: center j turns by assignment_j · window · angle about the carried axis.
FlowResult boneFrame(const Points& positions, const std::vector<Eigen::Quaternionf>& rotations,
                     const BoneRotate& bone, const RigidTransform& carry,
                     std::span<const float> assignment, float window);

}  // namespace tvm
