#pragma once
// The motion of the dribbled ball (see Prop): held against the outside of the right hand's
// palm (sunk into it a little, so the surfaces merge), dropped, falling on its own under
// gravity, bouncing once on the floor, rising back into the same hand at the top of its
// bounce and held from then on; it spins steadily while free. Gravity is what makes the drop
// and the rise fit between release and capture (a slow dribble on a short clip). Like the clips it
// is parameterised by the phase over the whole clip, so any frame count shows the same motion.
#include "pipeline/synth/clips.h"
#include "pipeline/synth/prop.h"

namespace tvm::synth {

struct BallMotion {
  float radius = 0.12f;    // a basketball on a 1.75 tall figure
  float sink = 0.015f;     // how deep the held ball presses into the hand
  double release = 0.3;    // phase at which the hand lets go
  double capture = 0.65;   // phase at which it catches the ball again
  double spinTurns = 1.5;  // turns about its own axis while free
};

// The ball's pose in every frame of `clip` played over `frames` frames.
Prop dribbledBall(const Humanoid& body, Clip clip, int frames, const BallMotion& motion = {});

// Where the held ball's center sits in the right hand's rest frame.
Eigen::Vector3f heldBallCenterRest(const Humanoid& body, const BallMotion& motion);

}  // namespace tvm::synth
