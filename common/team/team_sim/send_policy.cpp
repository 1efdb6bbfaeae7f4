#include "team/team_sim/send_policy.h"

#include <algorithm>
#include <cmath>

namespace naoloop::team_sim {

bool SendPolicy::changed(const team::TeammateState& now) const {
  if (now.fallen != last_.fallen || now.penalised != last_.penalised || now.ball_seen != last_.ball_seen)
    return true;
  if (config_.on_intention_change && now.intention != last_.intention) return true;
  if (now.ball_seen &&
      std::hypot(now.ball_x_m - last_.ball_x_m, now.ball_y_m - last_.ball_y_m) > config_.ball_change_m) {
    return true;
  }
  return std::hypot(now.pose.x_m - last_.pose.x_m, now.pose.y_m - last_.pose.y_m) > config_.pose_change_m;
}

bool SendPolicy::should_send(const team::TeammateState& now, double now_s, int budget_remaining,
                             double remaining_time_s) const {
  if (budget_remaining <= 0) return false;
  if (!has_sent_) return true;
  const double since_s = now_s - last_s_;
  const double remaining_s = std::max(0.0, remaining_time_s);
  const double team = static_cast<double>(config_.team_size);
  const double heartbeat_s = std::max(config_.heartbeat_s, team * remaining_s / budget_remaining);
  if (since_s >= heartbeat_s - 1e-9) return true;
  if (since_s < config_.min_interval_s - 1e-9 || !changed(now)) return false;
  const double reserve = team * remaining_s / config_.heartbeat_s;  // every robot's heartbeats to the end
  return budget_remaining - 1 >= reserve;
}

void SendPolicy::sent(const team::TeammateState& state, double now_s) {
  has_sent_ = true;
  last_ = state;
  last_s_ = now_s;
}

}  // namespace naoloop::team_sim
