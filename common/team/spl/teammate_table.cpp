#include "team/spl/teammate_table.h"

#include <cstdint>

namespace naoloop::spl {

team::TeammateState state_of_message(const TeamMessage& m) {
  team::TeammateState s;
  s.player = m.player;
  s.pose = team::Pose2{m.x_m, m.y_m, m.theta_rad};
  s.pose_std_m = m.pose_std_m;
  s.ball_seen = m.ball_seen;
  s.ball_x_m = m.ball_x_m;
  s.ball_y_m = m.ball_y_m;
  s.ball_age_s = m.ball_age_s;
  s.fallen = m.fallen;
  s.penalised = m.penalised;
  s.intention = m.intention < kIntentionNone ? static_cast<team::Role>(m.intention) : team::Role::kNone;
  return s;
}

bool TeammateTable::receive(const TeamMessage& message, double now_s) {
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

std::vector<team::TeammateState> TeammateTable::team(double now_s, const std::array<bool, 6>& penalised,
                                                     bool penalties_known) const {
  std::vector<team::TeammateState> out;
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    const Held& h = held_[static_cast<std::size_t>(p)];
    if (!h.message) continue;
    team::TeammateState s = state_of_message(*h.message);
    s.heard_age_s = now_s - h.received_s;
    if (penalties_known) s.penalised = penalised[static_cast<std::size_t>(p)];
    out.push_back(s);
  }
  return out;
}

int TeammateTable::heard_within(double now_s, double age_s) const {
  int n = 0;
  for (const Held& h : held_) {
    if (h.message && now_s - h.received_s <= age_s) ++n;
  }
  return n;
}

}  // namespace naoloop::spl
