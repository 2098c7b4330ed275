#pragma once
// Named animation clips for the sample humanoid, parameterised by phase ∈ [0, 1] over the
// whole clip so any frame count shows the same motion. Every pose is grounded: the lowest
// point of the body touches y = 0; clips other than `walk` also keep the feet in place
// horizontally, `walk` moves forward along +z.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/model/enum_names.h"
#include "pipeline/synth/humanoid.h"

namespace tvm::synth {

enum class Clip {
  Idle,   // breathing and a slight sway
  Squat,  // two squats, arms forward for balance
  Wave,   // right arm raised, forearm waving three times
  Walk,   // two gait cycles forward
  Touch   // right hand comes to rest on the belly and leaves: the surface's genus changes
};

const EnumNames<Clip>& clipNames();  // "idle", "squat", "wave", "walk", "touch"
std::string_view clipName(Clip clip);
std::optional<Clip> parseClip(std::string_view name);

Pose clipPose(const Humanoid& body, Clip clip, double phase);
// One pose per frame, frame f at phase f / (frames − 1).
std::vector<Pose> clipPoses(const Humanoid& body, Clip clip, int frames);

// Moves the root so the body's lowest point lies on y = 0 and, when `pinFeet`, the midpoint
// between the ankles keeps its rest position in x and z.
Pose grounded(const Humanoid& body, const std::vector<Eigen::Matrix3d>& local,
              Eigen::Vector3d rootTranslation, bool pinFeet);

// The lowest y of the body's primitives in `pose` (exact for capsules and ellipsoids).
float lowestPoint(const Humanoid& body, const Pose& pose);

}  // namespace tvm::synth
