// What a robot has heard from its team: the latest SPL team message (team_message.h) of every player
// (its own broadcast, heard back, included), with when it arrived. A message with a sequence number
// not newer than the one held (and the held one fresh) is stale and dropped; a sender silent for
// restart_after_s may start again from any sequence number (it restarted).
//
// team() gives common/team/core's input: heard_age_s = now - arrival; the ball age stays as the
// sender told it (make_snapshot adds the heard age once). The robot's own code for posts_roles and
// auction (common/team/team_robot): the team service and the in-process simulation both run it.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "team/core/team_state.h"
#include "team/spl/latest_per_player.h"
#include "team/spl/team_message.h"

namespace naoloop::spl {

// A team message as common/team/core's TeammateState (heard_age_s 0; intention 8 and beyond: kNone).
team::TeammateState state_of_message(const TeamMessage& message);

class TeammateTable {
 public:
  explicit TeammateTable(double restart_after_s = 10.0) : latest_(restart_after_s) {}

  // False (stale, or a player outside 1..5) if not newer than the message held for its player.
  bool receive(const TeamMessage& message, double now_s) { return latest_.receive(message, now_s); }
  // Every player heard, heard_age_s = now_s - arrival; `penalised` (index = player) from the
  // GameController overrides the heard flag when `penalties_known`.
  std::vector<team::TeammateState> team(double now_s, const std::array<bool, 6>& penalised,
                                        bool penalties_known) const;
  // Players heard within age_s of now_s.
  int heard_within(double now_s, double age_s) const { return latest_.heard_within(now_s, age_s); }
  const std::optional<TeamMessage>& held(int player) const { return latest_.held(player); }

 private:
  LatestPerPlayer<TeamMessage> latest_;
};

}  // namespace naoloop::spl
