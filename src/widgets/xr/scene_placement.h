#pragma once
// Where the scene stands in the room in VR mode: on the floor (y = 0 of the STAGE space, y
// up), a comfortable distance in front of the viewer, its front (+z, the desktop's front
// view) turned towards them, at true size when the sequence is in metres, else scaled to a
// given height. Recentring places it again in front of wherever the head is now.
#include <Eigen/Geometry>

#include "widgets/xr/xr_view_math.h"

namespace tvm {

enum class SceneSize {
  Auto,      // true size when the bounding box is a plausible body height in metres, else fit
  TrueSize,  // one scene unit is one metre
  FitHeight  // the bounding box is `fitHeight` metres tall
};

struct PlacementSettings {
  SceneSize size = SceneSize::Auto;
  double fitHeight = 1.7;  // metres
  double distance = 1.2;   // metres from the head to the scene's middle, on the floor
  double minMetres = 0.5;  // Auto: heights in [minMetres, maxMetres] are taken as metres
  double maxMetres = 2.5;
};

// Room metres per scene unit for a scene of these bounds (y up).
double placementScale(const Eigen::AlignedBox3d& bounds, const PlacementSettings& settings);

// The scene → room similarity: the middle of the bounding box's bottom face on the floor,
// `distance` ahead of the head along its forward direction projected on the floor, the
// scene's +z facing back to the head.
Similarity placeOnFloor(const Eigen::AlignedBox3d& bounds, const PlacementSettings& settings,
                        const RigidPose& head);

}  // namespace tvm
