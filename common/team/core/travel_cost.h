// Travel-time cost: how long a robot needs to reach a target, the cost every assignment compares.
//
//   t = t_walk(d + k_std * pose_std) + |heading error| / turn_speed + fallen_penalty
//
// t_walk is the time of a trapezoidal speed profile over the distance d (accelerate at a, cruise at
// v_max, decelerate at a): t_walk = d / v_max + v_max / a when d >= v_max^2 / a, else 2 sqrt(d / a).
// The heading error is the turn to face the target from the robot's heading (only when the target
// is farther than turn_distance_m; closer, the robot walks sideways). The pose uncertainty lengthens
// the walk (a robot unsure where it is will walk farther), and a fallen robot pays a penalty (it
// must stand up first). MRL's values: v_max 0.22 m/s, turning 0.25 rad/s.
#pragma once

#include "team/core/team_state.h"

namespace naoloop::team {

struct TravelCostParameters {
  double max_speed_mps = 0.22;
  double acceleration_mps2 = 0.3;
  double turn_speed_rad_s = 0.25;
  double turn_distance_m = 0.5;    // closer targets are reached without turning towards them
  double pose_std_weight = 1.0;    // metres of extra walk per metre of position standard deviation
  double fallen_penalty_s = 15.0;  // standing up, then finding the field again
};

// Seconds of a trapezoidal profile over distance_m (>= 0).
double trapezoid_time_s(double distance_m, double max_speed_mps, double acceleration_mps2);

// Seconds for this robot to reach (x, y) (the heading at the target is not charged).
double travel_time_s(const TeammateState& robot, double x_m, double y_m, const TravelCostParameters& p);

}  // namespace naoloop::team
