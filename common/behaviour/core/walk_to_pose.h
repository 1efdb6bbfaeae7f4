// Walking to a pose of the field frame (behaviour_types.h), in three stages by distance d to the
// target and bearing b of the target seen from the robot (robot frame):
//   far    (d >= align_distance_m): turn = k_turn * b; forward = v_max * cos(b) while |b| <
//          walk_bearing_rad, else 0 (turn on the spot first); no sideways step.
//   close  (d < align_distance_m): the target in the robot frame (x_r, y_r): forward = k_pos * x_r,
//          left = k_pos * y_r, turn = k_turn * (theta_target - theta).
//   at     d < tolerance and |theta_target - theta| < heading_tolerance_rad: stand, until d > leave_m
//          or the heading error exceeds twice its tolerance (hysteresis against dithering);
//          tolerance = max(arrive_m, std_tolerance_factor * position_std_m): an uncertain robot does
//          not chase its own noise.
// Every command is clamped to WalkLimits (each speed on its own; the turn keeps its sign).
#pragma once

#include "behaviour/core/behaviour_types.h"

namespace naoloop::behaviour {

// An angle in (-pi, pi].
double wrap_angle_rad(double angle_rad);

struct RobotPoint {
  double x_m = 0.0, y_m = 0.0;
};
// A field point as the robot at `robot` sees it (robot frame).
RobotPoint to_robot_frame(const team::Pose2& robot, double x_m, double y_m);

WalkCommand clamp_to_limits(WalkCommand command, const WalkLimits& limits);

struct GoToResult {
  BehaviourOutput output;  // kGoToPost, kAlign or kAtPost
  bool at_target = false;  // pass back as was_at_target next cycle
};

GoToResult walk_to_pose(const PoseEstimate& own, const team::Pose2& target, bool was_at_target,
                        const GoToParameters& parameters, const WalkLimits& limits);

}  // namespace naoloop::behaviour
