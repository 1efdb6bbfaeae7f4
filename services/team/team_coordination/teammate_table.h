// What this robot has heard from its team: the latest team message of every player (its own
// broadcast, heard back, included), with when it arrived. A message with a sequence number not
// newer than the one held (and the held one fresh) is stale and dropped; a sender silent for
// restart_after_s may start again from any sequence number (it restarted).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "team/core/team_state.h"
#include "team/spl/team_message.h"

namespace naoloop::team_coordination {

class TeammateTable {
 public:
  explicit TeammateTable(double restart_after_s = 10.0) : restart_after_s_(restart_after_s) {}

  // False (stale) if not newer than the message held for its player.
  bool receive(const spl::TeamMessage& message, double now_s);
  // Every player heard: its state with heard_age_s = now_s - arrival and the ball age grown by as
  // much; `penalised` (index = player) from the GameController overrides the heard flag when
  // `penalties_known`.
  std::vector<team::TeammateState> team(double now_s, const std::array<bool, 6>& penalised,
                                        bool penalties_known) const;
  int heard_within(double now_s, double age_s) const;
  const std::optional<spl::TeamMessage>& held(int player) const { return held_[player].message; }

 private:
  struct Held {
    std::optional<spl::TeamMessage> message;
    double received_s = 0.0;
  };
  double restart_after_s_;
  std::array<Held, 6> held_{};
};

}  // namespace naoloop::team_coordination
