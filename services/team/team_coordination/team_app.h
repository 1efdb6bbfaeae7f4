// The team coordination service of one robot: the league's protocols on one side, DDS on the other,
// common/team/core's TaskAssigner in between.
//
// WRITES  naoloop/team_state      (TeamState, reliable; own key, every team cycle: own state, the
//                                  bridge's counters)
//         naoloop/team_decision   (TeamDecision, reliable; own key, every team cycle: role, target
//                                  and task of every player, the hash, the cycle it answers)
//         naoloop/game_control    (GameControl, durable latest; own key, each accepted packet)
//         naoloop/team_ball       (BallEstimate, best effort; own key, every team cycle): the
//                                  freshest ball a teammate told (team_robot.h's teammates_ball),
//                                  known within 3 s, with the covariance team_wire.h gives it, for
//                                  this robot's localization
//         UDP team messages       (the method's: claims/claims_message.h, 42 bytes, or
//                                  spl/team_message.h, 27 bytes; to team_dest: the team's broadcast
//                                  address on a field, the simulator's relay on one machine) in
//                                  READY, SET and PLAYING while in play, when the method's send
//                                  policy and this robot's share of the message budget allow
//         UDP return data         (RGrt v4, to the GameController's address, return_port, 1 Hz)
// READS   naoloop/team_perception (TeamPerception, reliable; own key only): each sample is one team
//                                  cycle: its own pose and ball (from the simulator, or a robot's
//                                  ball tracking)
//         naoloop/robot_pose      (RobotPose, best effort; own key only): the localization's pose
//                                  and covariance; used instead of the perception's pose while one
//                                  arrived within pose_timeout_cycles team cycles (team_state says
//                                  which; cycles, not seconds, so a slow simulation ages it alike), a sample
//                                  that is not a pose (NaN, a negative variance) refused and counted
//         naoloop/ball_estimate   (BallEstimate, best effort; own key only): the localization's ball
//                                  filter; its ball (seen, where, how old) replaces the perception's
//                                  under the same rule, so the team messages carry the ball the
//                                  robot itself sees
//         UDP GameController data (RGme v18 on gc_port): state, kick-off, penalties, budget
//         UDP team messages       (on team_port; own broadcast heard back included)
// Every UDP packet is validated field by field; a refused one is counted by reason and dropped.
//
// The robot's code is common/team/team_robot's TeamRobot for the method (the code the in-process
// team simulation measures); this class only carries its packets and publishes what it decides.
// Each team cycle k (a perception): the waiting GameController packets and team messages to the
// robot -> own state (the perception, the GameController's penalty, the last decision's role as
// intention) -> the robot decides on what was heard (own message included, as every teammate hears
// it) -> its team message if its policy says so -> state and decision k on DDS.
// PARAMETERS
//   robot_id, player (1..5), team (1..255), method (claims | posts_roles | auction), formation_file
//   bind_address (where the UDP ports are bound), gc_port, return_port, team_port (default
//   10000 + team), team_dest (ADDR:PORT; default the broadcast 255.255.255.255:10000 + team)
//   send (posts_roles, auction; claims has its own, claims_send_policy.h): min_interval_s,
//   heartbeat_s, pose/ball change thresholds; budget_reserve
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "platform/dds/dds_options.h"
#include "platform/util/application.h"
#include "platform/util/stop_signal.h"
#include "team/core/roles.h"
#include "team/spl/endpoint.h"
#include "team/spl/send_policy.h"

namespace naoloop::team_coordination {

struct TeamConfig {
  std::string robot_id;
  int player = 1;
  int team = 1;
  team::AssignmentMethod method = team::AssignmentMethod::kPostsRoles;
  std::string formation_file;  // empty: config/team/formation.yaml
  std::string bind_address = "0.0.0.0";
  int gc_port = 3838;
  int return_port = 3939;
  int team_port = -1;     // -1: 10000 + team; 0: any free port
  std::string team_dest;  // empty: broadcast 255.255.255.255:<team port>
  int team_size = 5;
  int budget_reserve = 0;
  spl::SendPolicyConfig send{1.0, 6.0, 1.0, 1.0, 3.0};
  double duration_s = 0.0;       // 0: until stopped
  int pose_timeout_cycles = 10;  // a naoloop/robot_pose estimate not renewed for this many cycles is not used
};

// Counters at the end of a run.
struct TeamRunSummary {
  std::uint64_t cycles = 0;
  std::uint64_t messages_sent = 0, messages_received = 0, messages_dropped = 0;
  std::uint64_t gc_accepted = 0, gc_dropped = 0, returns_sent = 0, held_by_budget = 0;
  std::uint64_t robot_poses_refused = 0;  // naoloop/robot_pose samples with numbers that are not a pose
  std::string team_drops, gc_drops;       // by reason
};

class TeamApp final : public util::Application {
 public:
  TeamApp(const dds::DdsOptions& dds_options, const TeamConfig& config);
  ~TeamApp() override;
  // Runs until stop() or duration_s. One JSON line on stdout when the ports are bound ("ready":
  // tools and tests read the real ports from it), one at the end ("stopped": the counters).
  void run() override;
  void stop() override { stop_.request(); }
  // The bound UDP ports (the real ones when given as 0).
  spl::Endpoint gc_endpoint() const;
  spl::Endpoint team_endpoint() const;

 private:
  TeamRunSummary run_until_stopped();

  struct Impl;
  std::unique_ptr<Impl> impl_;
  util::StopSignal stop_;
};

}  // namespace naoloop::team_coordination
