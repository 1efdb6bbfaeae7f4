#include "team/spl/send_policy.h"

#include <algorithm>
#include <cmath>

namespace naoloop::spl {

SendPolicy::SendPolicy(SendPolicyConfig config) : config_(config) {}

bool SendPolicy::changed(const TeamMessage& c) const {
  if (!last_sent_) return true;
  const TeamMessage& l = *last_sent_;
  if (c.intention != l.intention || c.fallen != l.fallen || c.penalised != l.penalised ||
      c.ball_seen != l.ball_seen || c.assignment_hash != l.assignment_hash)
    return true;
  if (std::hypot(c.x_m - l.x_m, c.y_m - l.y_m) > config_.pose_change_m) return true;
  if (c.ball_seen && std::hypot(c.ball_x_m - l.ball_x_m, c.ball_y_m - l.ball_y_m) > config_.ball_change_m)
    return true;
  return false;
}

void SendPolicy::accrue(double now_s, const MessageBudget& budget) {
  if (!accrued_once_) {
    accrued_once_ = true;
    last_accrual_s_ = now_s;
    return;
  }
  const double dt = std::max(0.0, now_s - last_accrual_s_);
  last_accrual_s_ = now_s;
  const double interval = budget.pace_interval_s();
  if (budget.known() && std::isfinite(interval) && interval > 0)
    tokens_ = std::min(config_.burst, tokens_ + dt / interval);
}

bool SendPolicy::should_send(const TeamMessage& current, double now_s, const MessageBudget& budget) {
  accrue(now_s, budget);
  if (!budget.allows_send()) return false;
  if (budget.known() && tokens_ < 1.0) return false;
  const double since = now_s - last_sent_s_;
  if (since < config_.min_interval_s) return false;
  return changed(current) || since >= config_.heartbeat_s;
}

void SendPolicy::on_sent(const TeamMessage& message, double now_s) {
  last_sent_ = message;
  last_sent_s_ = now_s;
  tokens_ = std::max(0.0, tokens_ - 1.0);
}

}  // namespace naoloop::spl
