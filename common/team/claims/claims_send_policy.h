// When a claims robot sends: on an event, or as its heartbeat, inside the team's message budget.
//
// Events (B-Human: a change teammates cannot predict; HULKs: the striker re-announces its claim):
//   - urgent: this robot took or gave up the Leader claim, or made a new posts epoch; the message
//     is repeated at repeat_after_s (each entry once) so one loss does not hide it;
//   - relay: a teammate's message showed it holds an older claim or epoch than this robot;
//   - the Leader's time to the ball changed by more than time_change_s since its last message, or
//     this robot fell or stood up;
//   - heartbeat: leader_refresh_s for the claim's holder, heartbeat_s for the others.
// Pacing: never two messages within min_interval_s; heartbeats stretch to team_size * secs_left /
// remaining when the remaining budget would not last; events other than urgent ones are sent only
// while the budget after them still covers every robot's heartbeats to the end. The hard limit is
// spl::MessageBudget::allows_send() (this robot's share of what the GameController last announced).
#pragma once

#include <vector>

#include "team/spl/message_budget.h"

namespace naoloop::claims {

struct ClaimsSendConfig {
  double min_interval_s = 0.3;
  double heartbeat_s = 10.0;
  double leader_refresh_s = 3.0;
  double time_change_s = 1.5;
  std::vector<double> repeat_after_s{0.3, 1.0};
  int team_size = 5;
};

struct SendEvents {
  bool urgent = false;   // took or gave up the claim, made an epoch
  bool relay = false;    // a teammate is behind
  bool changed = false;  // time to ball or fallen changed
  bool holder = false;   // this robot holds the Leader claim
};

class ClaimsSendPolicy {
 public:
  explicit ClaimsSendPolicy(ClaimsSendConfig config = {}) : config_(config) {}

  // Whether to send now. budget: this robot's share; secs_left: the game's remaining seconds.
  bool should_send(const SendEvents& events, double now_s, const spl::MessageBudget& budget,
                   double secs_left);
  // Records a message sent at now_s.
  void on_sent(double now_s);
  // Notes an urgent event at now_s (schedules its repeats).
  void on_urgent(double now_s);

 private:
  ClaimsSendConfig config_;
  bool has_sent_ = false;
  double last_sent_s_ = -1e9;
  std::vector<double> repeats_due_s_;
};

}  // namespace naoloop::claims
