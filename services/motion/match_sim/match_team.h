// The team's side of a simulated match: the GameController's half (team_sim's half_script, its
// RoboCupGameControlData v18 packets on each robot's GameController port over UDP, lost at the
// team channel's rate), the team channel (team_sim's TeamRelay: the one lossy channel model), and
// the team cycle (0.1 s of simulated time) of every robot's naoloop-team.
//
// Team cycle k (at simulated time k x 0.1 s): the relay delivers the messages due at k -> the
// GameController packets due -> each robot's TeamPerception k (its own localization's newest pose and
// its own fall detector's word; its ball reaches naoloop-team on naoloop/ball_estimate) -> every robot's
// TeamDecision k, awaited at most decision_timeout_s of wall time (a missed one counted, the last kept) ->
// the relay collects the messages sent in k -> the team figures record k (team_sim's SyncMetricsRecorder, as
// sim-team). READS   naoloop/team_decision (every robot)   WRITES  naoloop/team_perception (every robot) The
// judge's truth (players' places, the ball) enters the figures only, never a robot.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "motion/match_world/match_world.h"
#include "platform/dds/messages.h"
#include "team/core/roles.h"
#include "team/spl/udp_socket.h"
#include "team/team_sim/claims_timeline.h"
#include "team/team_sim/game_controller_feed.h"
#include "team/team_sim/game_script.h"
#include "team/team_sim/sync_metrics.h"
#include "team/team_sim/team_relay.h"

namespace naoloop::match_sim {

inline constexpr double kTeamCycleS = 0.1;
// A penalty's length in the half's time (45 s of a 600 s half: the SPL penalty; team_sim's half_script).
inline constexpr double kPenaltyShare = 0.075;

struct MatchTeamConfig {
  int robots = 5;
  double seconds = 600.0;  // the half's length
  double loss_rate = 0.0;
  std::uint64_t seed = 1;
  double decision_timeout_s = 2.0;
};

class MatchTeam {
 public:
  MatchTeam(dds::Participant& participant, const MatchTeamConfig& config);

  // The relay's and the GameController's ends, for the robots' naoloop-team.
  spl::Endpoint relay_endpoint() const { return relay_.local(); }
  spl::Endpoint gc_return_endpoint() const { return gc_socket_.local(); }
  // Robot k's (1..N) GameController and team ports, from its first stdout line.
  void set_robot_ports(std::vector<spl::Endpoint> gc, std::vector<spl::Endpoint> team);
  bool discovered() const;
  // A robot's newest pose (own localization), for its perception.
  void note_pose(int robot, const msg::RobotPose& pose);
  // Whether a robot's own fall detector says it lies (naoloop/odometry), for its perception.
  void note_fallen(int robot, bool fallen);

  // After each world cycle: runs the team cycles that fell due.
  void on_cycle(const match_world::MatchWorld& world);

  team::GameInfo game_info() const { return gc_.info(); }
  // Our player p's penalty (1..N), and the referee's call of one from now on.
  bool penalised(int player) const { return gc_.penalised(player, false); }
  void call_penalty(int player, double duration_s) { gc_.penalise(player, false, duration_s); }
  double penalty_s() const { return kPenaltyShare * config_.seconds; }
  team::GameState state() const { return gc_.info().state; }
  int goals(bool opponent) const { return gc_.score(opponent); }
  team_sim::SyncMetrics figures() const;
  int missed_decisions() const { return missed_decisions_; }
  std::uint64_t cycles() const { return cycle_; }
  const team_sim::ClaimsTimeline& timeline() const { return timeline_; }

 private:
  void team_cycle(const match_world::MatchWorld& world);
  void publish_perceptions(double time_s);
  std::array<std::optional<team::Assignment>, 6> collect_decisions();
  team_sim::WorldTruth judge_truth(const match_world::MatchWorld& world) const;

  MatchTeamConfig config_;
  int budget_;
  team_sim::GameControllerModel gc_;
  team_sim::GameControllerFeed feed_;
  team_sim::TeamRelay relay_;
  spl::UdpSocket gc_socket_;
  std::vector<spl::Endpoint> robot_gc_;
  dds::TeamPerceptionWriter perception_writer_;
  dds::TeamDecisionReader decision_reader_;
  team_sim::SyncMetricsRecorder recorder_;
  team_sim::ClaimsTimeline timeline_;
  std::vector<std::optional<msg::RobotPose>> poses_;
  std::vector<bool> fallen_;  // each robot's own fall detector's
  std::array<std::optional<team::Assignment>, 6> last_{};
  std::uint64_t cycle_ = 0;
  int missed_decisions_ = 0;
};

}  // namespace naoloop::match_sim
