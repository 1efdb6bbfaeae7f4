// The ball of a benchmark world and what the robot's teammates say of it. Field frame: field/README.md.
//
// The ball lies still and is kicked every kick_period_s (the first kick at kick_period_s) to a spot
// drawn uniformly inside the field lines, rolling there in a straight line at roll_speed_mps.
// The teammates' ball is what the team's messages would give this robot: the true ball with the
// teammates' own localization and ball errors, N(0, team_ball_stddev_m) per axis, drawn once per
// team message (every team_message_period_s) and kept until the next; in each such period the team
// has seen the ball with team_seen_probability (else no teammates' ball until the next message).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "localization/field/field_dimensions.h"

namespace naoloop::percept_sim {

struct BallScriptParameters {
  double kick_period_s = 8.0;
  double roll_speed_mps = 1.5;
  double team_message_period_s = 1.0;
  double team_ball_stddev_m = 0.2;
  double team_seen_probability = 0.8;
};

struct TeamBall {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // field frame
  double stddev_m = 0.0;                                 // per axis
  bool rolling = false;  // the ball was rolling when the team said where it is
};

struct BallSample {
  Eigen::Vector2d true_position_m = Eigen::Vector2d::Zero();  // field frame; the camera simulation's
  std::optional<TeamBall> team;                               // what the team's messages say
};

// One sample per time of `times_s` (increasing). The ball starts at the centre mark. Throws
// std::invalid_argument for a period or speed that is not positive or a probability outside [0, 1].
std::vector<BallSample> simulate_ball(const std::vector<double>& times_s, const field::FieldDimensions& field,
                                      const BallScriptParameters& parameters, std::uint64_t seed);

}  // namespace naoloop::percept_sim
