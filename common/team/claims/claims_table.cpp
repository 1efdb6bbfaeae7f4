#include "team/claims/claims_table.h"

#include <cstdint>

namespace naoloop::claims {

bool ClaimsTable::receive(const ClaimsMessage& message, double now_s) {
  if (message.player < 1 || message.player > team::kMaxPlayers) return false;
  Held& h = held_[message.player];
  if (h.message && now_s - h.received_s < restart_after_s_) {
    const auto ahead =
        static_cast<std::int16_t>(static_cast<std::uint16_t>(message.sequence - h.message->sequence));
    if (ahead <= 0) return false;
  }
  h.message = message;
  h.received_s = now_s;
  return true;
}

team::TeammateState ClaimsTable::state(int player, double now_s, const team::Pose2& stand_in) const {
  team::TeammateState s;
  s.player = player;
  const Held& h = held_[static_cast<std::size_t>(player)];
  if (!h.message) {
    s.pose = stand_in;
    s.pose_std_m = 1.0;
    s.heard_age_s = 1e9;
    return s;
  }
  const ClaimsMessage& m = *h.message;
  s.pose = {m.x_m, m.y_m, m.theta_rad};
  s.pose_std_m = m.pose_std_m;
  s.ball_seen = m.ball_seen;
  s.ball_x_m = m.ball_x_m;
  s.ball_y_m = m.ball_y_m;
  s.heard_age_s = now_s - h.received_s;
  s.ball_age_s = m.ball_seen ? m.ball_age_s + s.heard_age_s : kBallAgeNever_s;
  s.fallen = m.fallen;
  s.intention = static_cast<team::Role>(m.own_role <= 8 ? m.own_role : 8);
  return s;
}

}  // namespace naoloop::claims
