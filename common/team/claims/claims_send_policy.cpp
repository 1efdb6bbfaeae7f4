#include "team/claims/claims_send_policy.h"

#include <algorithm>

namespace naoloop::claims {

void ClaimsSendPolicy::on_urgent(double now_s) {
  repeats_due_s_.clear();
  for (double after_s : config_.repeat_after_s) repeats_due_s_.push_back(now_s + after_s);
}

void ClaimsSendPolicy::accrue(double now_s, const spl::MessageBudget& budget, double secs_left,
                              double weight) {
  const double dt_s = accrued_once_ ? std::max(0.0, now_s - last_accrual_s_) : 0.0;
  if (!accrued_once_) tokens_ = config_.burst;  // a robot starts with a full bucket
  accrued_once_ = true;
  last_accrual_s_ = now_s;
  if (!budget.known()) return;
  const double remaining = budget.remaining() - budget.sent_since_update();
  const double rate_per_s =
      weight * std::max(0.0, remaining) / (config_.team_size * std::max(1.0, secs_left));
  tokens_ = std::min(config_.burst, tokens_ + dt_s * rate_per_s);
}

bool ClaimsSendPolicy::should_send(const SendEvents& events, double now_s, const spl::MessageBudget& budget,
                                   double secs_left) {
  // The holder and the authority at speaker_weight; the others share what is left (at most two speakers).
  const double team = config_.team_size;
  const double quiet_weight =
      std::max(0.1, (team - 2.0 * config_.speaker_weight) / std::max(1.0, team - 2.0));
  const int speaking = (events.holder ? 1 : 0) + (events.authority ? 1 : 0);
  accrue(now_s, budget, secs_left, speaking > 0 ? config_.speaker_weight * speaking : quiet_weight);
  if (!budget.allows_send()) return false;
  const double since_s = now_s - last_sent_s_;
  if (has_sent_ && since_s < config_.min_interval_s - 1e-9) return false;
  const bool repeat_due = !repeats_due_s_.empty() && now_s >= repeats_due_s_.front() - 1e-9;
  const double beat_s = events.holder ? config_.leader_refresh_s : config_.heartbeat_s;
  const bool beat_due = !has_sent_ || since_s >= beat_s - 1e-9;
  if (!budget.known()) return events.urgent || repeat_due || beat_due;
  if (events.urgent || repeat_due) return tokens_ >= 1.0 - config_.urgent_debt;
  if (beat_due) return tokens_ >= 1.0;
  return (events.relay || events.changed) && tokens_ >= config_.event_tokens;
}

void ClaimsSendPolicy::on_sent(double now_s) {
  has_sent_ = true;
  last_sent_s_ = now_s;
  tokens_ = std::max(-config_.urgent_debt, tokens_ - 1.0);
  while (!repeats_due_s_.empty() && repeats_due_s_.front() <= now_s + 1e-9)
    repeats_due_s_.erase(repeats_due_s_.begin());
}

}  // namespace naoloop::claims
