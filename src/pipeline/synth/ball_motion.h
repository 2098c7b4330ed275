#pragma once
// The motion of the dribbled ball (see Prop): held against the outside of a hand's palm
// (the right hand's; the left's in `wave`, whose right arm is raised above the ball's path),
// sunk into it a little so the surfaces merge, dropped, falling on its own under
// gravity, bouncing once on the floor, rising back into the same hand at the top of its
// bounce and held from then on; it spins steadily while free. Gravity is what makes the drop
// and the rise fit between release and capture (a slow dribble on a short clip). Like the clips it
// is parameterised by the phase over the whole clip, so any frame count shows the same motion.
#include "pipeline/synth/clips.h"
#include "pipeline/synth/prop.h"

namespace tvm::synth {

struct BallMotion {
  float radius = 0.12f;   // a basketball on a 1.75 tall figure
  float sink = 0.015f;    // how deep the held ball presses into the hand
  double release = 0.3;   // phase at which the hand lets go
  double capture = 0.65;  // phase at which it catches the ball again
  // How far out (horizontally, away from the palm) the bounce lands, so the ball leaves
  // a hand that keeps moving rather than the hand catching up with it.
  double bow = 0.15;
  double spinTurns = 1.5;  // turns about its own axis while free
};

// The ball's pose in every frame of `clip` played over `frames` frames.
Prop dribbledBall(const Humanoid& body, Clip clip, int frames, const BallMotion& motion = {});

// The hand bone that holds the ball in `clip`: "hand_r", or "hand_l" for wave.
const char* holdingHand(Clip clip);
// Where the held ball's center sits in the rest frame of `hand` (a hand bone's index).
Eigen::Vector3f heldBallCenterRest(const Humanoid& body, const BallMotion& motion, int hand);

}  // namespace tvm::synth
