// The swing foot between lift-off and touchdown, in the walk's ground frame (x forward, y left, z up
// from the floor; yaw counter-clockwise).
//
// Over the swing's phase s = (t - lift_off_s) / (touchdown_s - lift_off_s) in [0, 1]:
//   horizontal position and yaw:  from + (to - from) * (l s + (1 - l) q(s)),  q(s) = 10 s^3 - 15 s^4 + 6 s^5
//   with l = linear_share: 0 leaves and lands at rest; l > 0 trades that for a peak acceleration
//   (1 - l) 5.77 d / T^2 (d the step, T the swing), the foot leaving and landing at l d / T, as
//   Walk2014's swing does in the ground frame (l = 1/2 there: the body's constant speed plus a smooth
//   relative swing) -- the swing leg's reaction on the support foot is what twists it on the floor
//   height:                        height_m * 64 s^3 (1 - s)^3
// q is the quintic with zero velocity and acceleration at both ends, so the foot leaves and lands
// without a jolt; the height profile peaks at height_m at s = 1/2, and its velocity and acceleration
// are zero at both ends too (the foot is set down, not dropped). Before lift-off the foot is at
// `from`, after touchdown at `to`, on the floor.
#pragma once

#include <Eigen/Core>

namespace naoloop::preview_walk {

struct FootPose {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // the sole's centre
  double yaw_rad = 0.0;
};

struct Swing {
  FootPose from;  // where the foot lifts off (on the floor)
  FootPose to;    // where it lands (on the floor)
  double lift_off_s = 0.0;
  double touchdown_s = 0.0;
  double height_m = 0.02;
  double linear_share = 0.0;  // l above, in [0, 1)
};

// Throws std::invalid_argument naming what is wrong: times or height not finite, touchdown not after
// lift-off, a negative height, a linear share outside [0, 1).
void check_swing(const Swing& swing);

FootPose swing_foot_at(const Swing& swing, double t_s);

}  // namespace naoloop::preview_walk
