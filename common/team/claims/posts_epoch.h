// The posts as an epoch from one authority (NaoDevils' role suggestions, B-Human's positions by
// cost on the poses everyone was last told).
//
// The authority is the lowest-numbered robot in play as the GameController says. It matches the
// field players other than the Leader to the situation's other tasks (Leader2 by rank of time to
// the ball, the rest by MacAlpine's lexicographic min-max, common/team/core) and numbers the result
// with an epoch. Every message carries the epoch its sender knows; a robot adopts a newer epoch
// (uint16, wrapping; equal numbers: the lower authority). A new authority continues from the newest
// epoch it knows.
//
// resolve_roles() is what every robot runs each cycle on its own knowledge (the GameController's
// situation, players in play and keeper; the Leader claim; the epoch): a pure function, so robots
// that know the same three things claim the same roles, and roles stay a valid assignment while the
// epoch is older than the situation:
//   1. the GameController's keeper: GoalKeeper; the claim's holder (a field player in play): Leader;
//   2. tasks: the situation's list (Leader2 after the Leader when the epoch says so and is of this
//      situation), cut to the field players in play;
//   3. each other field player, by player number, takes the epoch's post for it (in another
//      situation: the first free task with the epoch's role) unless taken or cut; the robot the
//      epoch made Leader, if it is no longer Leader, takes the post the epoch gave the new Leader;
//   4. the rest, by player number, take the free tasks in priority order.
#pragma once

#include <array>
#include <vector>

#include "team/claims/claims_message.h"
#include "team/core/assignment.h"
#include "team/core/formation.h"
#include "team/core/team_state.h"

namespace naoloop::claims {

// a is newer than b (b without authority: any a with one).
bool epoch_newer(const PostsEpoch& a, const PostsEpoch& b);

// What every robot knows of the game, from its GameController (and the claim).
struct TeamFrame {
  team::Situation situation = team::Situation::kReadyOurKickoff;
  bool ready = true;  // not PLAYING: the kick-off placement
  bool our_kickoff = true;
  std::vector<int> field_players;  // in play, not the keeper, ascending
  int keeper = 0;                  // the GameController's goalkeeper when in play, else 0
  int leader = 0;                  // the claim's holder when a field player in play, else 0
  double ball_x_m = 0.0, ball_y_m = 0.0;
};

// The authority's plan. states[p]: what it last heard of player p (its own: fresh); `current`
// gives its holders a task bonus; leader2: MRL's rule holds.
PostsEpoch plan_posts(const team::Formation& formation, const TeamFrame& frame, bool leader2,
                      const std::array<team::TeammateState, 6>& states, const PostsEpoch& current);

// The longest walk of the plan's field players (for "re-plan only when the longest walk shrinks").
double longest_walk_s(const team::Formation& formation, const TeamFrame& frame, const PostsEpoch& posts,
                      const std::array<team::TeammateState, 6>& states);

// Every player's role, task and target (see the top of this file).
team::Assignment resolve_roles(const team::Formation& formation, const TeamFrame& frame,
                               const PostsEpoch& epoch);

}  // namespace naoloop::claims
