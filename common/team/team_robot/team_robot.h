// One robot's team coordination as the robot runs it, whatever carries its packets: it hears the
// GameController's packets and the team channel's datagrams (its own broadcast included), decides
// each cycle on its perception, and says when to send which bytes. The DDS service
// (services/team/team_coordination) feeds it from UDP sockets, the in-process team simulation
// (common/team/team_sim) from its channel model: both measure and play the same code.
//
// Methods:
//   posts_roles, auction: common/team/core's TaskAssigner on the SPL team message (27 bytes,
//     spl/team_message.h), spl::SendPolicy, spl::MessageBudget and spl::TeammateTable;
//   claims: claims::ClaimsRobot on its 42-byte message (claims/claims_message.h).
// Every method knows the game only from the GameController packets it received
// (claims::GameControllerView): who is in play, the keeper, the budget and the seconds left.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "team/claims/claims_send_policy.h"
#include "team/core/assignment.h"
#include "team/core/formation.h"
#include "team/core/roles.h"
#include "team/core/team_state.h"
#include "team/spl/drop_reason.h"
#include "team/spl/game_control_data.h"
#include "team/spl/send_policy.h"

namespace naoloop::team_robot {

// A ball a teammate told, aged to now: field frame, as the teammate's own localization placed it.
struct TeammateBall {
  int player = 0;
  double x_m = 0.0, y_m = 0.0;
  double age_s = 0.0;  // the teammate's age of it when sent plus the time since it was heard
};

class TeamRobot {
 public:
  virtual ~TeamRobot() = default;
  // One accepted GameController packet, received at now_s.
  virtual void on_game_controller(const spl::GameControlData& data, double now_s) = 0;
  // One datagram of the team channel (the robot's own included). nullopt: taken; else why it was
  // refused (a decoding reason, or kStale for a sequence not newer than the one held).
  virtual std::optional<spl::DropReason> on_datagram(const std::uint8_t* data, std::size_t size,
                                                     double now_s) = 0;
  std::optional<spl::DropReason> on_datagram(const std::vector<std::uint8_t>& bytes, double now_s) {
    return on_datagram(bytes.data(), bytes.size(), now_s);
  }
  // This cycle's decision from the robot's perception (own pose, ball, fallen).
  virtual team::Assignment decide(const team::TeammateState& perception, double now_s) = 0;
  // The bytes to broadcast now, if the robot's send policy and its share of the budget say so
  // (counted as sent).
  virtual std::optional<std::vector<std::uint8_t>> poll_send(double now_s) = 0;

  // Teammates (itself included) heard within age_s of now_s.
  virtual int heard_within(double now_s, double age_s) const = 0;
  // The freshest ball a teammate (never this robot) told, aged to now_s; nullopt when none did.
  // What a robot's localization weighs its own ball sightings against (the field's two halves look
  // alike; the ball does not).
  virtual std::optional<TeammateBall> teammates_ball(double now_s) const = 0;
  // Sends the policy wanted for a change but this robot's share of the budget held back.
  virtual std::uint64_t sends_held_by_budget() const = 0;
};

struct TeamRobotConfig {
  team::AssignmentMethod method = team::AssignmentMethod::kPostsRoles;
  team::Formation formation = team::default_formation();
  int player = 1;
  int team = 1;
  int team_size = team::kMaxPlayers;                    // robots sharing the message budget
  int budget_reserve = 0;                               // messages kept back for the end of the game
  spl::SendPolicyConfig send{1.0, 6.0, 1.0, 1.0, 3.0};  // posts_roles, auction
  claims::ClaimsSendConfig claims_send;                 // claims
};

// Throws std::invalid_argument for a player outside 1..team_size.
std::unique_ptr<TeamRobot> make_team_robot(const TeamRobotConfig& config);

}  // namespace naoloop::team_robot
