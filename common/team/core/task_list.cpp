#include "team/core/task_list.h"

#include <algorithm>
#include <cmath>

namespace naoloop::team {
namespace {

constexpr double kFieldMargin_m = 0.1;

Pose2 facing(double x_m, double y_m, double look_x_m, double look_y_m) {
  const double dx = look_x_m - x_m;
  const double dy = look_y_m - y_m;
  return {x_m, y_m, std::hypot(dx, dy) > 1e-9 ? std::atan2(dy, dx) : 0.0};
}

}  // namespace

Situation situation_of(const GameInfo& game, const Formation& formation) {
  if (game.state == GameState::kPlaying) {
    return game.our_kickoff && game.secs_since_playing < formation.palang_duration_s
               ? Situation::kPlayingOurKickoff
               : Situation::kPlaying;
  }
  return game.our_kickoff ? Situation::kReadyOurKickoff : Situation::kReadyTheirKickoff;
}

std::vector<TaskSpec> active_tasks(const Formation& formation, Situation situation, bool leader2_active,
                                   int field_players) {
  std::vector<TaskSpec> tasks = formation.tasks(situation);
  if (leader2_active) {
    TaskSpec leader2;
    leader2.role = Role::kLeader2;
    tasks.insert(tasks.begin() + (tasks.empty() ? 0 : 1), leader2);
  }
  tasks.resize(std::min(tasks.size(), static_cast<std::size_t>(std::max(0, field_players))));
  return tasks;
}

Pose2 task_target(const TaskSpec& task, const Formation& formation, double ball_x_m, double ball_y_m,
                  bool ready, bool our_kickoff) {
  const FieldGeometry& field = formation.field;
  double x = 0.0, y = 0.0;
  switch (task.role) {
    case Role::kLeader: {
      if (ready)
        return {our_kickoff ? formation.leader.kickoff_our_x_m : formation.leader.kickoff_their_x_m, 0.0,
                0.0};
      const double gx = field.opponent_goal_x_m() - ball_x_m;
      const double gy = -ball_y_m;
      const double n = std::max(1e-9, std::hypot(gx, gy));
      x = ball_x_m - formation.leader.behind_ball_m * gx / n;
      y = ball_y_m - formation.leader.behind_ball_m * gy / n;
      return {x, y, std::atan2(gy, gx)};
    }
    case Role::kLeader2:
      x = ball_x_m - formation.leader2.behind_ball_m;
      y = ball_y_m;
      break;
    case Role::kSupporter:
      x = ball_x_m + task.x_m;
      y = ball_y_m + (ball_y_m > 0.0 ? -task.y_m : task.y_m);  // towards the middle of the field
      break;
    default:
      x = std::clamp(task.x_m + task.follow_ball_x * ball_x_m, task.min_x_m, task.max_x_m);
      y = task.y_m + task.follow_ball_y * ball_y_m;
      break;
  }
  field.clamp_inside(&x, &y, kFieldMargin_m);
  return facing(x, y, ball_x_m, ball_y_m);
}

Pose2 keeper_target(const Formation& formation, double ball_x_m, double ball_y_m) {
  const double y = std::clamp(formation.keeper.follow_ball_y * ball_y_m, -formation.keeper.max_abs_y_m,
                              formation.keeper.max_abs_y_m);
  return facing(formation.keeper.x_m, y, ball_x_m, ball_y_m);
}

}  // namespace naoloop::team
