// What a claims robot has heard: the latest message of every teammate with when it arrived. A
// message whose sequence is not newer than the one held (and the held one fresh) is stale and
// dropped; a sender silent for restart_after_s may start again from any sequence (it restarted).
// The same rule as spl::TeammateTable's (spl/latest_per_player.h), for ClaimsMessage.
#pragma once

#include <array>
#include <optional>

#include "team/claims/claims_message.h"
#include "team/core/team_state.h"
#include "team/spl/latest_per_player.h"

namespace naoloop::claims {

class ClaimsTable {
 public:
  explicit ClaimsTable(double restart_after_s = 10.0) : latest_(restart_after_s) {}

  // False (stale, or a player outside 1..5) if not kept.
  bool receive(const ClaimsMessage& message, double now_s) { return latest_.receive(message, now_s); }
  const std::optional<ClaimsMessage>& held(int player) const { return latest_.held(player); }
  double received_s(int player) const { return latest_.received_s(player); }
  // Teammates other than `except` heard within age_s of now_s.
  int heard_within(double now_s, double age_s, int except) const {
    return latest_.heard_within(now_s, age_s, except);
  }
  // Player p's state as last told (heard_age_s from now_s; the ball age grown by as much), or, never
  // heard, a stand-in at `stand_in` (B-Human enters a player never heard with dummy data).
  team::TeammateState state(int player, double now_s, const team::Pose2& stand_in) const;

 private:
  spl::LatestPerPlayer<ClaimsMessage> latest_;
};

}  // namespace naoloop::claims
