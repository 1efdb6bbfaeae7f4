// The tasks handed out in a situation and where each of them is for a given ball.
#pragma once

#include <vector>

#include "team/core/formation.h"
#include "team/core/team_state.h"

namespace naoloop::team {

// READY, SET, INITIAL and FINISHED use the ready formation of the coming kick-off; PLAYING uses
// playing_our_kickoff for palang_duration_s after our kick-off, else playing.
Situation situation_of(const GameInfo& game, const Formation& formation);

// The situation's tasks, Leader2 inserted after the Leader when `leader2_active`, cut to
// `field_players` entries.
std::vector<TaskSpec> active_tasks(const Formation& formation, Situation situation, bool leader2_active,
                                   int field_players);

// Where a task is for the ball at (ball_x_m, ball_y_m), facing the ball (the Leader faces the
// opponent goal). `ready`: the kick-off placement (the Leader at its kick-off spot).
Pose2 task_target(const TaskSpec& task, const Formation& formation, double ball_x_m, double ball_y_m,
                  bool ready, bool our_kickoff);

// The keeper's place for the ball.
Pose2 keeper_target(const Formation& formation, double ball_x_m, double ball_y_m);

}  // namespace naoloop::team
