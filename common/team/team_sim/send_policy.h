// When a robot sends its state: on change, plus a heartbeat, paced so the team's message budget
// lasts the game.
//
// The SPL budget (1200 messages per game) is about one message per second for the whole team, so a
// robot can send every ~5 s. The policy:
//   - heartbeat: at the latest heartbeat_s after its last message (stretched when the remaining budget
//     would not last: team_size * remaining_time / remaining_budget);
//   - on change (fallen/penalised/ball seen changed, the ball estimate moved more than ball_change_m,
//     the pose more than pose_change_m, the intention changed), not sooner than min_interval_s after
//     the last message, and only while the budget left after it still covers every robot's
//     heartbeats to the end (remaining_budget - 1 >= team_size * remaining_time / heartbeat_s);
//   - never with no budget left.
// The heartbeat must stay shorter than the assigners' teammate_timeout_s.
#pragma once

#include "team/core/team_state.h"

namespace naoloop::team_sim {

struct SendPolicyConfig {
  double heartbeat_s = 6.0;
  double min_interval_s = 1.0;
  double ball_change_m = 1.0;
  double pose_change_m = 1.0;
  bool on_intention_change = true;
  int team_size = team::kMaxPlayers;
};

class SendPolicy {
 public:
  explicit SendPolicy(SendPolicyConfig config = {}) : config_(config) {}

  // Whether to send `now` (the robot's state with its current intention) at now_s, with the team's
  // remaining budget and the remaining game time.
  bool should_send(const team::TeammateState& now, double now_s, int budget_remaining,
                   double remaining_time_s) const;
  // Records a message that was sent.
  void sent(const team::TeammateState& state, double now_s);

 private:
  bool changed(const team::TeammateState& now) const;

  SendPolicyConfig config_;
  bool has_sent_ = false;
  team::TeammateState last_;
  double last_s_ = 0.0;
};

}  // namespace naoloop::team_sim
