#include "team/claims/posts_epoch.h"

#include <algorithm>
#include <cstdint>

#include "team/core/min_max_assignment.h"
#include "team/core/task_list.h"
#include "team/core/travel_cost.h"

namespace naoloop::claims {
namespace {

using team::Role;
using team::TaskSpec;

std::vector<TaskSpec> tasks_of(const team::Formation& formation, team::Situation situation, bool leader2,
                               int field_players) {
  return team::active_tasks(formation, situation, leader2, field_players);
}

bool epoch_of_situation(const PostsEpoch& e, const TeamFrame& f) {
  return e.authority != 0 && e.situation == static_cast<int>(f.situation);
}

// The task each field player other than the Leader wants from the epoch (-1: none), before the
// conflicts are settled.
int wanted_task(const team::Formation& formation, const TeamFrame& frame, const PostsEpoch& epoch,
                const std::vector<TaskSpec>& tasks, int player) {
  if (epoch.authority == 0) return -1;
  int from = player;
  if (player == epoch.leader && frame.leader != 0 && frame.leader != player) from = frame.leader;
  const int task = epoch.post[static_cast<std::size_t>(from)];
  if (task < 0) return -1;
  if (epoch_of_situation(epoch, frame)) return task;
  const auto old_tasks =
      tasks_of(formation, static_cast<team::Situation>(epoch.situation), epoch.leader2, team::kMaxPlayers);
  if (task >= static_cast<int>(old_tasks.size())) return -1;
  const Role role = old_tasks[static_cast<std::size_t>(task)].role;
  for (std::size_t t = 1; t < tasks.size(); ++t) {
    if (tasks[t].role == role) return static_cast<int>(t);
  }
  return -1;
}

}  // namespace

bool epoch_newer(const PostsEpoch& a, const PostsEpoch& b) {
  if (a.authority == 0) return false;
  if (b.authority == 0) return true;
  const int ahead = static_cast<std::int16_t>(static_cast<std::uint16_t>(a.epoch - b.epoch));
  if (ahead != 0) return ahead > 0;
  return a.authority < b.authority;
}

team::Assignment resolve_roles(const team::Formation& formation, const TeamFrame& frame,
                               const PostsEpoch& epoch) {
  team::Assignment a;
  if (frame.keeper != 0) {
    a.role_of_player[static_cast<std::size_t>(frame.keeper)] = Role::kGoalKeeper;
    a.target_of_player[static_cast<std::size_t>(frame.keeper)] =
        team::keeper_target(formation, frame.ball_x_m, frame.ball_y_m);
  }
  const int n = static_cast<int>(frame.field_players.size());
  const bool leader2 = epoch_of_situation(epoch, frame) && epoch.leader2;
  // Without a Leader the others keep as many tasks as with one.
  const std::vector<TaskSpec> tasks =
      tasks_of(formation, frame.situation, leader2, frame.leader != 0 ? n : n + 1);
  std::vector<bool> taken(tasks.size(), false);
  std::vector<int> waiting;
  if (frame.leader != 0 && !tasks.empty()) {
    a.task_of_player[static_cast<std::size_t>(frame.leader)] = 0;
    taken[0] = true;
  }
  if (!tasks.empty()) taken[0] = true;  // the Leader's task goes only to the claim's holder
  for (int p : frame.field_players) {
    if (p == frame.leader) continue;
    const int t = wanted_task(formation, frame, epoch, tasks, p);
    if (t > 0 && t < static_cast<int>(tasks.size()) && !taken[static_cast<std::size_t>(t)]) {
      taken[static_cast<std::size_t>(t)] = true;
      a.task_of_player[static_cast<std::size_t>(p)] = t;
    } else {
      waiting.push_back(p);
    }
  }
  std::size_t next = 1;
  for (int p : waiting) {
    while (next < tasks.size() && taken[next]) ++next;
    if (next >= tasks.size()) break;
    taken[next] = true;
    a.task_of_player[static_cast<std::size_t>(p)] = static_cast<int>(next);
  }
  for (int p : frame.field_players) {
    const auto i = static_cast<std::size_t>(p);
    const int t = a.task_of_player[i];
    if (t < 0) continue;
    const TaskSpec& task = tasks[static_cast<std::size_t>(t)];
    a.role_of_player[i] = task.role;
    a.target_of_player[i] =
        team::task_target(task, formation, frame.ball_x_m, frame.ball_y_m, frame.ready, frame.our_kickoff);
  }
  return a;
}

namespace {

// The robots that take posts in a plan: the field players but the Leader.
std::vector<int> post_takers(const TeamFrame& frame) {
  std::vector<int> out;
  for (int p : frame.field_players) {
    if (p != frame.leader) out.push_back(p);
  }
  return out;
}

double task_cost_s(const team::Formation& formation, const TeamFrame& frame, const TaskSpec& task,
                   const team::TeammateState& robot) {
  if (task.role == Role::kLeader2)
    return team::travel_time_s(robot, frame.ball_x_m, frame.ball_y_m, formation.travel);
  const team::Pose2 target =
      team::task_target(task, formation, frame.ball_x_m, frame.ball_y_m, frame.ready, frame.our_kickoff);
  return team::travel_time_s(robot, target.x_m, target.y_m, formation.travel);
}

}  // namespace

PostsEpoch plan_posts(const team::Formation& formation, const TeamFrame& frame, bool leader2,
                      const std::array<team::TeammateState, 6>& states, const PostsEpoch& current) {
  PostsEpoch e;
  e.situation = static_cast<int>(frame.situation);
  e.leader2 = leader2;
  e.leader = frame.leader;
  const int n = static_cast<int>(frame.field_players.size());
  const std::vector<TaskSpec> tasks =
      tasks_of(formation, frame.situation, leader2, frame.leader != 0 ? n : n + 1);
  const std::vector<int> takers = post_takers(frame);
  std::vector<int> chosen(takers.size(), -1);
  std::size_t first_post = 1;
  if (leader2 && tasks.size() > 1 && tasks[1].role == Role::kLeader2) {  // by rank of time to the ball
    int best = -1;
    double best_s = 0.0;
    for (std::size_t i = 0; i < takers.size(); ++i) {
      const double c = task_cost_s(formation, frame, tasks[1], states[static_cast<std::size_t>(takers[i])]);
      if (best < 0 || c < best_s) {
        best = static_cast<int>(i);
        best_s = c;
      }
    }
    if (best >= 0) chosen[static_cast<std::size_t>(best)] = 1;
    first_post = 2;
  }
  std::vector<std::size_t> free_takers;
  for (std::size_t i = 0; i < takers.size(); ++i) {
    if (chosen[i] < 0) free_takers.push_back(i);
  }
  std::vector<std::vector<double>> cost(free_takers.size());
  for (std::size_t i = 0; i < free_takers.size(); ++i) {
    const int p = takers[free_takers[i]];
    for (std::size_t t = first_post; t < tasks.size(); ++t) {
      double c = task_cost_s(formation, frame, tasks[t], states[static_cast<std::size_t>(p)]);
      if (epoch_of_situation(current, frame) &&
          current.post[static_cast<std::size_t>(p)] == static_cast<int>(t))
        c -= formation.hysteresis.task_bonus_s;
      cost[i].push_back(c);
    }
  }
  const std::vector<int> matched = team::min_max_assignment(cost);
  for (std::size_t i = 0; i < free_takers.size(); ++i) {
    if (matched[i] >= 0) chosen[free_takers[i]] = matched[i] + static_cast<int>(first_post);
  }
  for (std::size_t i = 0; i < takers.size(); ++i) e.post[static_cast<std::size_t>(takers[i])] = chosen[i];
  if (frame.leader != 0) e.post[static_cast<std::size_t>(frame.leader)] = 0;
  return e;
}

double longest_walk_s(const team::Formation& formation, const TeamFrame& frame, const PostsEpoch& posts,
                      const std::array<team::TeammateState, 6>& states) {
  const team::Assignment a = resolve_roles(formation, frame, posts);
  const int n = static_cast<int>(frame.field_players.size());
  const std::vector<TaskSpec> tasks =
      tasks_of(formation, frame.situation, epoch_of_situation(posts, frame) && posts.leader2,
               frame.leader != 0 ? n : n + 1);
  double longest = 0.0;
  for (int p : post_takers(frame)) {
    const int t = a.task_of_player[static_cast<std::size_t>(p)];
    if (t <= 0) continue;
    longest = std::max(longest, task_cost_s(formation, frame, tasks[static_cast<std::size_t>(t)],
                                            states[static_cast<std::size_t>(p)]));
  }
  return longest;
}

}  // namespace naoloop::claims
