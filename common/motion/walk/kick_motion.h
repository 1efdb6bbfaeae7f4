// The kick as a function of time: the torso shifts over the support foot, the kicking foot lifts
// (drawn back), swings forward, returns under the hip, goes down, and the torso shifts back.
//
//   shift    [0, t1):  torso lateral = -side * shift_m * smooth(t / shift_s)   (side +1: left foot kicks)
//   lift     [t1, t2): kicking sole z = lift_height_m * smooth, x = -back_m * smooth
//   swing    [t2, t3): x from -back_m to +forward_m (smooth)
//   return   [t3, t4): x from +forward_m to 0
//   lower    [t4, t5): z from lift_height_m to 0
//   unshift  [t5, T):  torso back between the feet
// While lifted the kicking sole moves with half the torso shift: y = torso_lateral / 2 * z / lift_height_m
// (the leg's hip and ankle roll stay within their limits).
// smooth(s) = (1 - cos(pi s)) / 2 over each phase, so every position and speed is continuous.
#pragma once

#include "motion/walk/gait_step.h"

namespace naoloop::walk {

struct KickPose {
  double torso_left_m = 0.0;  // lateral torso shift (towards +y)
  FootPlace kicking;          // offset of the kicking sole from its stand place
  double kicking_lift_m = 0.0;
};

KickPose kick_pose(const KickParameters& k, double t_s, bool kick_left);

}  // namespace naoloop::walk
