// When a claims robot sends: on an event, or as its heartbeat, inside the team's message budget.
//
// Events (B-Human: a change teammates cannot predict; HULKs: the striker re-announces its claim):
//   - urgent: this robot took or gave up the Leader claim, or made a new posts epoch; the message
//     is repeated at repeat_after_s (each entry once) so one loss does not hide it;
//   - relay: a teammate's message showed it holds an older claim or epoch than this robot;
//   - changed: the Leader's time to the ball changed by more than time_change_s since its last
//     message, or this robot fell or stood up;
//   - heartbeat: every leader_refresh_s for the claim's holder, heartbeat_s for the others.
// Pacing: tokens accrue at this robot's share of the pace that spends the remaining budget evenly
// to the end, remaining / (team_size * secs_left) per second (the GameController's remaining
// budget, so what a quiet teammate leaves raises everyone's pace), speaker_weight times that for the
// claim's holder and the posts' authority, who speak most (the others' weight is what leaves the
// team's sum at team_size), up to `burst`; every message
// spends one. Heartbeats need one token, relays and changes event_tokens; urgent messages and their
// repeats may borrow up to urgent_debt (paid back by the accrual). Never two messages within min_interval_s.
// The hard limit is spl::MessageBudget::allows_send() (this robot's share of what the GameController last
// announced).
#pragma once

#include <vector>

#include "team/spl/message_budget.h"

namespace naoloop::claims {

struct ClaimsSendConfig {
  double min_interval_s = 0.3;
  double heartbeat_s = 20.0;
  double leader_refresh_s = 6.0;
  double time_change_s = 1.5;
  std::vector<double> repeat_after_s{0.3, 0.7, 1.0, 1.3};
  double burst = 5.0;
  double event_tokens = 1.0;  // tokens a relay or a change needs (more keeps some for urgent ones)
  double speaker_weight = 1.5;
  double urgent_debt = 0.0;  // an urgent message or its repeat may take the bucket this far below 0  // the
                             // claim's holder and the authority accrue this times the share
  int team_size = 5;
};

struct SendEvents {
  bool urgent = false;     // took or gave up the claim, made an epoch
  bool relay = false;      // a teammate is behind
  bool changed = false;    // time to ball or fallen changed
  bool holder = false;     // this robot holds the Leader claim
  bool authority = false;  // this robot makes the posts' epochs
};

class ClaimsSendPolicy {
 public:
  explicit ClaimsSendPolicy(ClaimsSendConfig config = {}) : config_(config) {}

  // Whether to send now. budget: this robot's share; secs_left: the game's remaining seconds.
  bool should_send(const SendEvents& events, double now_s, const spl::MessageBudget& budget,
                   double secs_left);
  // Records a message sent at now_s (spends a token).
  void on_sent(double now_s);
  // Notes an urgent event at now_s (schedules its repeats).
  void on_urgent(double now_s);
  double tokens() const { return tokens_; }

 private:
  void accrue(double now_s, const spl::MessageBudget& budget, double secs_left, double weight);

  ClaimsSendConfig config_;
  bool has_sent_ = false;
  double last_sent_s_ = -1e9;
  double tokens_ = -1.0;  // set to burst at the first accrual
  bool accrued_once_ = false;
  double last_accrual_s_ = 0.0;
  std::vector<double> repeats_due_s_;
};

}  // namespace naoloop::claims
