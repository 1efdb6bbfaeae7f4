// Between the behaviour service's samples and common/behaviour's types, every number checked.
//
// The team ball: the team decision (idl/team.idl TeamDecision) carries no ball of its own, but in
// PLAYING the Leader's target is the point behind_ball_m (the formation's LeaderSpec) behind the team
// ball on the line to the opponent goal, facing the goal (common/team/core/task_list.cpp
// task_target), so ball = target + behind_ball_m (cos theta, sin theta). That is the ball the team
// decided on; its age is the decision's (the wire says nothing of when the ball was seen).
#pragma once

#include <optional>
#include <string>

#include "behaviour/core/behaviour_types.h"
#include "platform/dds/messages.h"

namespace naoloop::behaviour_control {

// The pose and its spread (square roots of the larger eigenvalue of the x-y block and of the theta
// variance); nullopt if a number is not finite or the covariance is not one. `why` names the fault.
std::optional<behaviour::PoseEstimate> pose_from_wire(const msg::RobotPose& pose, std::string* why);

// This robot's order (its role and target, the Palang's post) and the team ball implied by the
// Leader's target (known in PLAYING while a Leader is assigned); nullopt for a player outside 1..5
// or a target that is not finite.
struct DecisionView {
  int player = 0;
  behaviour::TeamOrder order;
  behaviour::TeamBall ball;
};
std::optional<DecisionView> decision_from_wire(const msg::TeamDecision& decision, bool playing,
                                               double behind_ball_m, std::string* why);

// The game as the behaviour sees it (secs_since_playing left 0: the service keeps that time).
behaviour::GameView game_from_wire(const msg::GameControl& game, int player);

msg::WalkRequest walk_request_to_wire(const behaviour::WalkCommand& command, const std::string& robot_id,
                                      std::uint32_t request_id, std::uint64_t stamp_ns);

}  // namespace naoloop::behaviour_control
