// One robot of the in-process team as the simulation drives it: the robot's own code for one method,
// fed with bytes as on the wire. posts_roles and auction run common/team/core's TaskAssigner with
// the SPL team message (spl/team_message.h), spl::SendPolicy, spl::MessageBudget and
// spl::TeammateTable, as services/team/team_coordination does; claims runs claims::ClaimsRobot.
// Every robot knows the game only from the GameController packets it received
// (claims::GameControllerView).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "team/claims/claims_send_policy.h"
#include "team/core/assignment.h"
#include "team/core/formation.h"
#include "team/core/roles.h"
#include "team/core/team_state.h"
#include "team/spl/game_control_data.h"
#include "team/spl/send_policy.h"

namespace naoloop::team_sim {

class SimRobot {
 public:
  virtual ~SimRobot() = default;
  virtual void on_game_controller(const spl::GameControlData& data, double now_s) = 0;
  // One datagram of the team channel (the robot's own included); refused ones are dropped.
  virtual void on_datagram(const std::vector<std::uint8_t>& bytes, double now_s) = 0;
  // This cycle's decision from the robot's perception.
  virtual team::Assignment decide(const team::TeammateState& perception, double now_s) = 0;
  // The bytes to broadcast now, if the robot's send policy says so.
  virtual std::optional<std::vector<std::uint8_t>> poll_send(double now_s) = 0;
};

struct SimRobotConfig {
  team::AssignmentMethod method = team::AssignmentMethod::kPostsRoles;
  team::Formation formation = team::default_formation();
  int player = 1;
  int team = 1;
  spl::SendPolicyConfig send{1.0, 6.0, 1.0, 1.0, 3.0};  // services/team/team_coordination's defaults
  claims::ClaimsSendConfig claims_send;
};

std::unique_ptr<SimRobot> make_sim_robot(const SimRobotConfig& config);

}  // namespace naoloop::team_sim
