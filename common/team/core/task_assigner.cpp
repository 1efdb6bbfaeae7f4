#include "team/core/task_assigner.h"

#include <cstddef>
#include <stdexcept>
#include <string>

#include "team/core/auction.h"
#include "team/core/min_max_assignment.h"
#include "team/core/task_list.h"
#include "team/core/travel_cost.h"

namespace naoloop::team {
namespace {

// The tasks handed out by time to the ball (Table 2.1: the closest, the second closest).
bool is_ranked_by_ball(Role role) { return role == Role::kLeader || role == Role::kLeader2; }

// What forces a new assignment when it changes: the task list and the robots in play.
std::uint32_t signature(Situation situation, bool leader2, const TeamSnapshot& snap, std::size_t tasks) {
  std::uint32_t s = static_cast<std::uint32_t>(situation) | (leader2 ? 0x10u : 0u) |
                    (static_cast<std::uint32_t>(tasks) << 8);
  for (const TeammateState& t : snap.active) s |= 1u << (16 + t.player);
  return s;
}

// Cost of robot r for task t, with the previous holder's bonus. Leader and Leader2 cost the time to
// the ball (the Leader's in READY: to its kick-off spot); the Supporter and the posts the time to
// their place.
struct TaskCost {
  const Formation& formation;
  double bx, by;  // the team ball
  bool ready, our_kickoff;
  const Assignment* last;  // the previous assignment; null before the first

  double operator()(const TeammateState& r, const TaskSpec& task) const {
    const Pose2 target = task_target(task, formation, bx, by, ready, our_kickoff);
    const bool ball_role = is_ranked_by_ball(task.role) && !(ready && task.role == Role::kLeader);
    double c = ball_role ? travel_time_s(r, bx, by, formation.travel)
                         : travel_time_s(r, target.x_m, target.y_m, formation.travel);
    const bool holder =
        formation.hysteresis.bonus_from_intention
            ? r.intention == task.role
            : last != nullptr && last->role_of_player[static_cast<std::size_t>(r.player)] == task.role;
    if (holder) {
      if (task.role == Role::kLeader) {
        c -= ready ? formation.hysteresis.leader_bonus_ready_s : formation.hysteresis.leader_bonus_s;
      } else {
        c -= formation.hysteresis.task_bonus_s;
      }
    }
    return c;
  }
};

// MRL's Leader2 rule with its hysteresis: the ball is deep in our half and the Leader (lowest cost
// for the Leader task: both methods agree on it) is beyond it. `active`: the rule held last cycle.
bool leader2_holds(const std::vector<const TeammateState*>& field, const TaskSpec& leader_task,
                   const TaskCost& cost_of, const Leader2Rule& rule, bool active) {
  const TeammateState* leader = nullptr;
  double best = 0.0;
  for (const TeammateState* r : field) {
    const double c = cost_of(*r, leader_task);
    if (leader == nullptr || c < best) {
      best = c;
      leader = r;
    }
  }
  const double bx = cost_of.bx;
  const double lx = leader->pose.x_m;
  if (active) return bx < rule.ball_x_below_m + rule.hysteresis_m && lx > bx - rule.leader_beyond_ball_m;
  return bx < rule.ball_x_below_m - rule.hysteresis_m && lx > bx + rule.leader_beyond_ball_m;
}

// Leader and Leader2 by rank, in list order; then the Supporter's place and the posts by
// lexicographic min-max matching. cost[robot][task]; the task of each robot, -1 for none.
std::vector<int> rank_then_match(const std::vector<TaskSpec>& tasks,
                                 const std::vector<std::vector<double>>& cost) {
  std::vector<int> robot_to_task(cost.size(), -1);
  std::vector<std::size_t> post_tasks;
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    if (!is_ranked_by_ball(tasks[t].role)) {
      post_tasks.push_back(t);
      continue;
    }
    int winner = -1;
    for (std::size_t r = 0; r < cost.size(); ++r) {
      if (robot_to_task[r] >= 0) continue;
      if (winner < 0 || cost[r][t] < cost[static_cast<std::size_t>(winner)][t]) winner = static_cast<int>(r);
    }
    if (winner >= 0) robot_to_task[static_cast<std::size_t>(winner)] = static_cast<int>(t);
  }
  std::vector<std::size_t> free_robots;
  for (std::size_t r = 0; r < cost.size(); ++r) {
    if (robot_to_task[r] < 0) free_robots.push_back(r);
  }
  std::vector<std::vector<double>> post_cost(free_robots.size(), std::vector<double>(post_tasks.size()));
  for (std::size_t i = 0; i < free_robots.size(); ++i) {
    for (std::size_t j = 0; j < post_tasks.size(); ++j) post_cost[i][j] = cost[free_robots[i]][post_tasks[j]];
  }
  const std::vector<int> matched = min_max_assignment(post_cost);
  for (std::size_t i = 0; i < free_robots.size(); ++i) {
    if (matched[i] >= 0) {
      robot_to_task[free_robots[i]] = static_cast<int>(post_tasks[static_cast<std::size_t>(matched[i])]);
    }
  }
  return robot_to_task;
}

}  // namespace

TaskAssigner::TaskAssigner(Formation formation, AssignmentMethod method, int own_player)
    : formation_(std::move(formation)), method_(method), own_player_(own_player) {
  if (own_player < 1 || own_player > kMaxPlayers) {
    throw std::invalid_argument("TaskAssigner: player must be 1.." + std::to_string(kMaxPlayers) + ", got " +
                                std::to_string(own_player));
  }
  if (method == AssignmentMethod::kClaims)
    throw std::invalid_argument(
        "TaskAssigner: claims is common/team/claims' ClaimsRobot, not a TaskAssigner method");
}

void TaskAssigner::reset() {
  last_ = Assignment{};
  has_last_ = false;
  adopted_s_ = 0.0;
  last_signature_ = 0;
  leader2_active_ = false;
}

Assignment TaskAssigner::decide(const std::vector<TeammateState>& team, const GameInfo& game, double now_s) {
  const TeamSnapshot snap = make_snapshot(team, game, formation_);
  const bool ready = game.state != GameState::kPlaying;
  const Situation situation = situation_of(game, formation_);
  const double bx = snap.ball_x_m;
  const double by = snap.ball_y_m;

  std::vector<const TeammateState*> field;  // robots that can take a field task, by player number
  for (const TeammateState& s : snap.active) {
    if (s.player != 1) field.push_back(&s);
  }
  const TaskCost cost_of{formation_, bx, by, ready, game.our_kickoff, has_last_ ? &last_ : nullptr};

  // The Leader decides the Leader2 rule.
  bool leader2 = false;
  if (!ready && field.size() >= 2 && !formation_.tasks(situation).empty()) {
    leader2 = leader2_holds(field, formation_.tasks(situation).front(), cost_of, formation_.leader2,
                            leader2_active_);
  }

  const std::vector<TaskSpec> tasks =
      active_tasks(formation_, situation, leader2, static_cast<int>(field.size()));
  std::vector<std::vector<double>> cost(field.size(), std::vector<double>(tasks.size(), 0.0));
  for (std::size_t r = 0; r < field.size(); ++r) {
    for (std::size_t t = 0; t < tasks.size(); ++t) cost[r][t] = cost_of(*field[r], tasks[t]);
  }
  const std::vector<int> robot_to_task =
      method_ == AssignmentMethod::kAuction ? sequential_auction(cost) : rank_then_match(tasks, cost);

  Assignment a;
  if (snap.keeper_active) {
    a.role_of_player[1] = Role::kGoalKeeper;
    a.target_of_player[1] = keeper_target(formation_, bx, by);
  }
  for (std::size_t r = 0; r < field.size(); ++r) {
    const int t = robot_to_task[r];
    if (t < 0) continue;
    const auto p = static_cast<std::size_t>(field[r]->player);
    a.role_of_player[p] = tasks[static_cast<std::size_t>(t)].role;
    a.task_of_player[p] = t;
  }

  // Minimum hold: keep the previous assignment while nothing forces a change.
  const std::uint32_t sig = signature(situation, leader2, snap, tasks.size());
  if (has_last_ && !a.same_tasks(last_)) {
    if (sig == last_signature_ && now_s - adopted_s_ < formation_.hysteresis.min_hold_s) {
      a.role_of_player = last_.role_of_player;
      a.task_of_player = last_.task_of_player;
    } else {
      adopted_s_ = now_s;
    }
  } else if (!has_last_) {
    adopted_s_ = now_s;
  }
  for (std::size_t r = 0; r < field.size(); ++r) {
    const auto p = static_cast<std::size_t>(field[r]->player);
    if (a.task_of_player[p] >= 0) {
      a.target_of_player[p] = task_target(tasks[static_cast<std::size_t>(a.task_of_player[p])], formation_,
                                          bx, by, ready, game.our_kickoff);
    }
  }

  last_ = a;
  has_last_ = true;
  last_signature_ = sig;
  leader2_active_ = leader2;
  return a;
}

}  // namespace naoloop::team
