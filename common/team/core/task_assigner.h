// One robot's task assignment: from the states it has heard (its own included) and the game state to
// a role and a target for every player. One TaskAssigner per robot; it keeps the hysteresis state (the
// previous assignment and when it was adopted).
//
// Each cycle:
//   1. snapshot (team_snapshot.h): robots in play, team ball;
//   2. player 1 is the GoalKeeper when in play (a penalised or silent keeper: nobody is keeper);
//   3. the situation's task list (task_list.h), Leader2 added while its rule holds, cut to the number
//      of field players;
//   4. costs: travel time (travel_cost.h): Leader and Leader2 to the ball, the Supporter and the posts
//      to their place; the previous holder of a task gets the hysteresis bonus (the Leader's is larger);
//   5. kPostsRoles: Leader (lowest time to the ball) and Leader2 (the second lowest) by rank, then the
//      Supporter's place (relative to the ball) and the posts by min-max matching
//      (min_max_assignment.h), so that at our kick-off the Palang comes from the side line;
//      kAuction: every task in list order to the lowest bidder still free (auction.h);
//   6. hold: if the new assignment differs from the previous one, the previous one was adopted less
//      than min_hold_s ago and nothing forces a change (the same task list and the same robots in
//      play), the previous one is kept (with targets for the current ball).
// Robots that pass the same inputs, in the same order of cycles, return the same assignments.
#pragma once

#include <vector>

#include "team/core/assignment.h"
#include "team/core/formation.h"
#include "team/core/team_snapshot.h"

namespace naoloop::team {

class TaskAssigner {
 public:
  TaskAssigner(Formation formation, AssignmentMethod method, int own_player);

  Assignment decide(const std::vector<TeammateState>& team, const GameInfo& game, double now_s);

  int own_player() const { return own_player_; }
  AssignmentMethod method() const { return method_; }
  const Formation& formation() const { return formation_; }
  // The last decision (all kNone before the first).
  const Assignment& last() const { return last_; }
  // Whether the last decision had the Leader2 rule on.
  bool leader2_active() const { return leader2_active_; }
  // Forget the hysteresis state (as after a restart).
  void reset();

 private:
  Formation formation_;
  AssignmentMethod method_;
  int own_player_;
  Assignment last_;
  bool has_last_ = false;
  double adopted_s_ = 0.0;
  std::uint32_t last_signature_ = 0;  // the task list and the robots in play of the last decision
  bool leader2_active_ = false;
};

}  // namespace naoloop::team
