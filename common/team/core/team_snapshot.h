// What the assignment is computed from: the robots in play and the team ball, derived from the
// heard states alone, so robots that heard the same thing derive the same snapshot.
#pragma once

#include <vector>

#include "team/core/formation.h"
#include "team/core/team_state.h"

namespace naoloop::team {

struct TeamSnapshot {
  // In play: player 1..5, not penalised, heard within the formation's teammate_timeout_s (a NaN age
  // is never heard, a negative one, from clocks apart, counts as just heard); one entry per player
  // (the most recently heard), sorted by player number. Fallen robots stay (they pay).
  std::vector<TeammateState> active;
  bool keeper_active = false;  // player 1 is in `active`
  // The team ball: the seen ball with the smallest age now (ball_age_s + heard_age_s), ties to the
  // lower player; in READY/SET/INITIAL the centre mark (the kick-off). No ball seen: the centre.
  double ball_x_m = 0.0, ball_y_m = 0.0;
  int ball_source_player = 0;  // 0: no robot has seen it (or not PLAYING)
};

TeamSnapshot make_snapshot(const std::vector<TeammateState>& team, const GameInfo& game,
                           const Formation& formation);

}  // namespace naoloop::team
