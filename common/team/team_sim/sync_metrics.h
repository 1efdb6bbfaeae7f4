// How well the team agrees, measured cycle by cycle.
//
// Counted cycles: READY, SET and PLAYING. A robot is "in play" when it is not penalised; its decision
// is its Assignment, its claimed role the role it gives itself.
//   sync_rate: the fraction of counted cycles (with at least two robots in play) in which every robot
//     in play holds an Assignment with the same hash();
//   flicker_per_min: changes of a robot's claimed role per robot in play per minute of counted time,
//     not counting changes within settle_s after a change of game state or kicking team or of the set
//     of robots in play (those are the game's, not the assignment's);
//   aba_oscillations: changes back to the role held before the last one within 5 s (also excluding
//     those changes);
//   cycles_without_leader / cycles_two_leaders: PLAYING cycles in which no robot / two or more robots
//     claim Leader (Leader2 not counted);
//   cycles_two_keepers: counted cycles in which two or more robots claim GoalKeeper;
//   leader_time_to_ball_s: median over episodes, an episode starting when PLAYING starts or a kicked
//     ball comes to rest, ending when a robot claiming Leader is within reach_m of the ball (episodes
//     cut by the end of PLAYING are dropped);
//   budget_used: messages sent / message budget of the run; messages_per_min per minute of the run;
//     bytes_per_message the mean size; budget_exceeded: sends refused because the budget was spent;
//   the figures of validity_metrics.h (valid claims, one Leader, re-convergence, leader view sync);
//     view_sync_rate is sync_rate.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "team/core/assignment.h"
#include "team/core/formation.h"
#include "team/core/team_state.h"
#include "team/team_sim/team_world.h"
#include "team/team_sim/validity_metrics.h"

namespace naoloop::team_sim {

struct SyncMetrics {
  double sync_rate = 0.0;
  double flicker_per_min = 0.0;
  int aba_oscillations = 0;
  int cycles_without_leader = 0;
  int cycles_two_leaders = 0;
  int cycles_two_keepers = 0;
  double leader_time_to_ball_s = 0.0;  // NaN: no episode ended
  int leader_episodes = 0;
  double budget_used = 0.0;
  int messages_sent = 0;
  int message_budget = 0;
  int cycles_counted = 0;
  ValidityFigures validity;
  double messages_per_min = 0.0;
  double bytes_per_message = 0.0;  // NaN: bytes not counted
  int budget_exceeded = 0;
};

class SyncMetricsRecorder {
 public:
  // palang_duration_s: the formation's switch from playing_our_kickoff to playing, a change of the
  // game's (like a state change) for the flicker count.
  explicit SyncMetricsRecorder(double cycle_s, double settle_s = 1.0, double reach_m = 0.3,
                               double palang_duration_s = 15.0);

  // One cycle: the game, every player's decision (empty for robots out of play: penalised) and the
  // world's truth (for the Leader's distance to the ball).
  void record(const team::GameInfo& game, const std::array<std::optional<team::Assignment>, 6>& decisions,
              const WorldTruth& truth);
  // The formation whose task lists say when the Defender is due (default_formation() unless set).
  void set_formation(const team::Formation& formation) { validity_ = ValidityRecorder(cycle_s_, formation); }
  // bytes_sent < 0: not counted; refused: sends the channel refused for the budget.
  SyncMetrics finish(int messages_sent, int message_budget, long long bytes_sent = -1, int refused = 0) const;

 private:
  double cycle_s_, settle_s_, reach_m_, palang_duration_s_;
  bool previous_palang_window_ = false;
  bool ball_was_rolling_ = false;
  double time_s_ = 0.0;
  int counted_ = 0, with_two_ = 0, synced_ = 0;
  double counted_robot_minutes_ = 0.0;
  int flicker_ = 0, aba_ = 0;
  int no_leader_ = 0, two_leaders_ = 0, two_keepers_ = 0;
  bool have_previous_ = false;
  team::GameState previous_state_ = team::GameState::kInitial;
  bool previous_kickoff_ = false;
  std::uint32_t previous_in_play_ = 0;
  double last_disturbance_s_ = -1e9;
  std::array<team::Role, 6> role_{};
  std::array<team::Role, 6> role_before_{};
  std::array<double, 6> changed_s_{};
  double episode_start_s_ = -1.0;
  std::vector<double> leader_times_s_;
  ValidityRecorder validity_;
};

}  // namespace naoloop::team_sim
