#include "team/team_coordination/teammate_table.h"

#include "team/team_coordination/team_wire.h"

namespace naoloop::team_coordination {

bool TeammateTable::receive(const spl::TeamMessage& message, double now_s) {
  if (message.player < 1 || message.player > team::kMaxPlayers) return false;
  Held& h = held_[message.player];
  if (h.message && now_s - h.received_s < restart_after_s_) {
    // Newer in the wrapping uint16 sense.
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
    const Held& h = held_[p];
    if (!h.message) continue;
    team::TeammateState s = state_from_message(*h.message);
    s.heard_age_s = now_s - h.received_s;
    if (s.ball_seen) s.ball_age_s += s.heard_age_s;
    if (penalties_known) s.penalised = penalised[p];
    out.push_back(s);
  }
  return out;
}

int TeammateTable::heard_within(double now_s, double age_s) const {
  int n = 0;
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    if (held_[p].message && now_s - held_[p].received_s <= age_s) ++n;
  }
  return n;
}

}  // namespace naoloop::team_coordination
