#include "team/team_sim/teammate_inbox.h"

namespace naoloop::team_sim {

void TeammateInbox::receive(const TeamMessage& message, double now_s) {
  if (message.sender < 1 || message.sender > team::kMaxPlayers) return;
  Held& h = held_[static_cast<std::size_t>(message.sender)];
  if (h.valid && message.sent_cycle < h.sent_cycle) return;  // an older message arriving late
  h.valid = true;
  h.sent_cycle = message.sent_cycle;
  h.received_s = now_s;
  h.state = message.state;
  h.state.player = message.sender;
}

std::vector<team::TeammateState> TeammateInbox::team(double now_s,
                                                     const std::array<bool, 6>& penalised) const {
  std::vector<team::TeammateState> out;
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    const Held& h = held_[static_cast<std::size_t>(p)];
    if (!h.valid) continue;
    team::TeammateState s = h.state;
    s.heard_age_s = now_s - h.received_s;
    s.penalised = penalised[static_cast<std::size_t>(p)];
    out.push_back(s);
  }
  return out;
}

}  // namespace naoloop::team_sim
