// When a robot sends its team message: on a change that matters to its teammates, or as a
// heartbeat, never faster than min_interval_s, and only with a token of the budget's pace.
//
// Tokens accrue at 1 / MessageBudget::pace_interval_s() per second up to `burst`; a message spends
// one. While no GameController has been heard there is no budget and no token is needed. A change is:
// intention, fallen, penalised, ball seen, or the assignment hash different from the last message sent, or
// the pose or the ball moved more than its threshold. MessageBudget::allows_send() is the hard limit.
#pragma once

#include <optional>

#include "team/spl/message_budget.h"
#include "team/spl/team_message.h"

namespace naoloop::spl {

struct SendPolicyConfig {
  double min_interval_s = 0.5;  // never two messages closer than this
  double heartbeat_s = 2.0;     // at the latest after this long (if the budget allows)
  double pose_change_m = 0.5;   // pose moved this far since the last message: a change
  double ball_change_m = 0.5;   // ball moved this far: a change
  double burst = 3.0;           // tokens kept at most
};

class SendPolicy {
 public:
  explicit SendPolicy(SendPolicyConfig config = {});

  // Whether to send `current` now (time in seconds, any monotonic origin).
  bool should_send(const TeamMessage& current, double now_s, const MessageBudget& budget);
  // Records that `message` was sent at now_s (spends a token).
  void on_sent(const TeamMessage& message, double now_s);

  bool changed(const TeamMessage& current) const;
  double tokens() const { return tokens_; }

 private:
  void accrue(double now_s, const MessageBudget& budget);

  SendPolicyConfig config_;
  std::optional<TeamMessage> last_sent_;
  double last_sent_s_ = -1e9;
  double last_accrual_s_ = 0.0;
  bool accrued_once_ = false;
  double tokens_ = 1.0;
};

}  // namespace naoloop::spl
