#include "team/claims/claims_send_policy.h"

#include <algorithm>

namespace naoloop::claims {

void ClaimsSendPolicy::on_urgent(double now_s) {
  repeats_due_s_.clear();
  for (double after_s : config_.repeat_after_s) repeats_due_s_.push_back(now_s + after_s);
}

bool ClaimsSendPolicy::should_send(const SendEvents& events, double now_s, const spl::MessageBudget& budget,
                                   double secs_left) {
  if (!budget.allows_send()) return false;
  const double since_s = now_s - last_sent_s_;
  if (has_sent_ && since_s < config_.min_interval_s - 1e-9) return false;
  if (!budget.known()) return events.urgent || !has_sent_ || since_s >= config_.heartbeat_s;
  const double remaining = budget.remaining() - budget.sent_since_update();
  if (remaining < 1) return false;
  const double team = config_.team_size;
  const double stretch_s = team * std::max(0.0, secs_left) / remaining;
  const double beat_s = std::max(events.holder ? config_.leader_refresh_s : config_.heartbeat_s, stretch_s);
  if (!has_sent_ || since_s >= beat_s - 1e-9) return true;
  const bool repeat_due = !repeats_due_s_.empty() && now_s >= repeats_due_s_.front() - 1e-9;
  if (events.urgent || repeat_due) return true;
  if (!events.relay && !events.changed) return false;
  // Every robot's heartbeats to the end (the holder's faster refresh included).
  const double reserve = secs_left * ((team - 1) / config_.heartbeat_s + 1.0 / config_.leader_refresh_s);
  return remaining - 1 >= reserve;
}

void ClaimsSendPolicy::on_sent(double now_s) {
  has_sent_ = true;
  last_sent_s_ = now_s;
  while (!repeats_due_s_.empty() && repeats_due_s_.front() <= now_s + 1e-9)
    repeats_due_s_.erase(repeats_due_s_.begin());
}

}  // namespace naoloop::claims
