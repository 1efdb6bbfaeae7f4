// What one robot has heard: the latest message of every player (its own looped-back broadcast
// included), turned into the TaskAssigner's input with the age of each. Penalties come from the
// GameController, which every robot hears, so they overlay the heard flags.
#pragma once

#include <array>
#include <vector>

#include "team/core/team_state.h"
#include "team/team_sim/lossy_channel.h"

namespace naoloop::team_sim {

class TeammateInbox {
 public:
  // Keeps the message if it is newer than the one held for its sender.
  void receive(const TeamMessage& message, double now_s);
  // Every player heard so far, heard_age_s = now_s - when it was received; `penalised[p]` from the
  // GameController replaces the heard flag.
  std::vector<team::TeammateState> team(double now_s, const std::array<bool, 6>& penalised) const;

 private:
  struct Held {
    bool valid = false;
    std::uint64_t sent_cycle = 0;
    double received_s = 0.0;
    team::TeammateState state;
  };
  std::array<Held, 6> held_{};
};

}  // namespace naoloop::team_sim
