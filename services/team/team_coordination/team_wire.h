// Conversions between common/team/core's types and the team IDL (idl/team.idl).
// Role and game-state enumerations keep common/team/core's order on both wires.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "platform/dds/messages.h"
#include "team/core/assignment.h"
#include "team/core/roles.h"
#include "team/core/team_state.h"
#include "team/spl/game_control_data.h"
#include "team/team_robot/team_robot.h"

namespace naoloop::team_coordination {

msg::TeamRole role_to_wire(team::Role role);
team::Role role_from_wire(msg::TeamRole role);
// A team message's intention byte (0..8) as a Role; out of range: kNone.
team::Role role_from_index(int index);

msg::TeamAssignmentMethod method_to_wire(team::AssignmentMethod method);

msg::TeamPerception perception_to_wire(const team::TeammateState& state, const std::string& robot_id,
                                       std::uint32_t cycle, double time_s);
// Player, intention and heard age are left as in TeammateState's defaults but for `player`.
team::TeammateState perception_from_wire(const msg::TeamPerception& perception, int player);

// A localization's estimate as the team uses it: the pose and one standard deviation of position
// (the square root of the larger eigenvalue of the x-y covariance). nullopt if a number is not
// finite or the covariance is not a covariance (a negative variance, a correlation beyond 1).
struct LocalizedPose {
  team::Pose2 pose;
  double pose_std_m = 0.0;
};
std::optional<LocalizedPose> localized_pose_from_wire(const msg::RobotPose& pose);
// A ball estimate the team can use: position and age finite, the age >= 0.
bool ball_estimate_usable(const msg::BallEstimate& ball);

// The teammates' ball for `robot_id`'s localization: known when a teammate told one within
// kTeamBallKnownFor_s; its covariance is what the teammate's own localization and ball errors
// leave (kTeamBallStddev_m per axis) grown by how far a ball may have rolled since
// (kTeamBallDrift_mps per second of age). The messages carry no covariance of their own.
inline constexpr double kTeamBallKnownFor_s = 3.0;
inline constexpr double kTeamBallStddev_m = 0.3;
inline constexpr double kTeamBallDrift_mps = 0.3;
msg::BallEstimate team_ball_to_wire(const std::optional<team_robot::TeammateBall>& ball,
                                    const std::string& robot_id, std::uint64_t stamp_ns);

msg::TeamDecision decision_to_wire(const team::Assignment& assignment, const std::string& robot_id,
                                   std::uint32_t cycle, int player, team::AssignmentMethod method,
                                   int teammates_heard);
team::Assignment decision_from_wire(const msg::TeamDecision& decision);

// The GameController's data as common/team/core sees it; kStandby counts as kInitial.
team::GameState game_state_from_gc(spl::GcState state);
msg::TeamGameState game_state_to_wire(spl::GcState state);

}  // namespace naoloop::team_coordination
