#include "team/core/formation.h"

#include <cmath>
#include <optional>

#include "platform/config/yaml_fields.h"
#include "platform/util/config_dir.h"

namespace naoloop::team {
namespace {

using config::Fields;
using config::Range;

constexpr int kMaxFieldTasks = kMaxPlayers - 1;

TaskSpec post(Role role, double x_m, double y_m) {
  TaskSpec t;
  t.role = role;
  t.x_m = x_m;
  t.y_m = y_m;
  return t;
}

TaskSpec following(Role role, double x_m, double y_m, double fx, double fy, double min_x_m, double max_x_m) {
  TaskSpec t = post(role, x_m, y_m);
  t.follow_ball_x = fx;
  t.follow_ball_y = fy;
  t.min_x_m = min_x_m;
  t.max_x_m = max_x_m;
  return t;
}

void read_field(const std::optional<Fields>& f, FieldGeometry* g) {
  if (!f) return;
  f->allow_only({"length_m", "width_m", "penalty_area_length_m", "penalty_area_width_m", "goal_area_length_m",
                 "goal_area_width_m", "goal_width_m", "centre_circle_diameter_m", "penalty_mark_distance_m",
                 "border_strip_m", "line_width_m"});
  const Range size = Range::positive(100.0);
  g->length_m = f->number_or("length_m", g->length_m, size);
  g->width_m = f->number_or("width_m", g->width_m, size);
  g->penalty_area_length_m = f->number_or("penalty_area_length_m", g->penalty_area_length_m, size);
  g->penalty_area_width_m = f->number_or("penalty_area_width_m", g->penalty_area_width_m, size);
  g->goal_area_length_m = f->number_or("goal_area_length_m", g->goal_area_length_m, size);
  g->goal_area_width_m = f->number_or("goal_area_width_m", g->goal_area_width_m, size);
  g->goal_width_m = f->number_or("goal_width_m", g->goal_width_m, size);
  g->centre_circle_diameter_m = f->number_or("centre_circle_diameter_m", g->centre_circle_diameter_m, size);
  g->penalty_mark_distance_m = f->number_or("penalty_mark_distance_m", g->penalty_mark_distance_m, size);
  g->border_strip_m = f->number_or("border_strip_m", g->border_strip_m, Range::closed(0.0, 10.0));
  g->line_width_m = f->number_or("line_width_m", g->line_width_m, Range::positive(1.0));
  if (g->penalty_area_length_m >= g->length_m / 2) {
    throw f->error("penalty_area_length_m", "must be shorter than half the field length");
  }
  if (g->penalty_area_width_m > g->width_m || g->goal_width_m > g->width_m) {
    throw f->error("penalty_area_width_m", "the penalty area and the goal must fit the field's width");
  }
}

void read_travel(const std::optional<Fields>& f, TravelCostParameters* p) {
  if (!f) return;
  f->allow_only({"max_speed_mps", "acceleration_mps2", "turn_speed_rad_s", "turn_distance_m",
                 "pose_std_weight", "fallen_penalty_s"});
  p->max_speed_mps = f->number_or("max_speed_mps", p->max_speed_mps, Range::positive(5.0));
  p->acceleration_mps2 = f->number_or("acceleration_mps2", p->acceleration_mps2, Range::positive(20.0));
  p->turn_speed_rad_s = f->number_or("turn_speed_rad_s", p->turn_speed_rad_s, Range::positive(10.0));
  p->turn_distance_m = f->number_or("turn_distance_m", p->turn_distance_m, Range::closed(0.0, 10.0));
  p->pose_std_weight = f->number_or("pose_std_weight", p->pose_std_weight, Range::closed(0.0, 100.0));
  p->fallen_penalty_s = f->number_or("fallen_penalty_s", p->fallen_penalty_s, Range::closed(0.0, 10000.0));
}

void read_hysteresis(const std::optional<Fields>& f, HysteresisParameters* h) {
  if (!f) return;
  f->allow_only(
      {"leader_bonus_s", "leader_bonus_ready_s", "task_bonus_s", "min_hold_s", "bonus_from_intention"});
  const Range r = Range::closed(0.0, 60.0);
  h->leader_bonus_s = f->number_or("leader_bonus_s", h->leader_bonus_s, r);
  h->leader_bonus_ready_s = f->number_or("leader_bonus_ready_s", h->leader_bonus_ready_s, r);
  h->task_bonus_s = f->number_or("task_bonus_s", h->task_bonus_s, r);
  h->min_hold_s = f->number_or("min_hold_s", h->min_hold_s, r);
  h->bonus_from_intention = f->flag_or("bonus_from_intention", h->bonus_from_intention);
}

std::vector<TaskSpec> read_tasks(const Fields& situations, const std::string& key,
                                 const FieldGeometry& field) {
  std::vector<TaskSpec> tasks;
  const std::vector<Fields> list = situations.maps(key, 1, kMaxFieldTasks);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Fields& f = list[i];
    f.allow_only({"role", "x_m", "y_m", "follow_ball_x", "follow_ball_y", "min_x_m", "max_x_m"});
    TaskSpec t;
    const std::string name =
        f.choice("role", {"Leader", "Supporter", "Defender", "Halfback", "Forward", "Palang"});
    role_from_name(name, &t.role);
    if ((i == 0) != (t.role == Role::kLeader)) {
      throw f.error("role", "the Leader must be the first task of the list, and the only Leader");
    }
    const double hx = field.half_length_m();
    const double hy = field.half_width_m();
    if (t.role == Role::kSupporter) {
      t.x_m = f.number_or("x_m", -1.0, Range::closed(-field.length_m, field.length_m));
      t.y_m = f.number_or("y_m", 0.8, Range::closed(-field.width_m, field.width_m));
    } else if (t.role != Role::kLeader) {
      t.x_m = f.number("x_m", Range::closed(-hx, hx));
      t.y_m = f.number("y_m", Range::closed(-hy, hy));
    }
    t.follow_ball_x = f.number_or("follow_ball_x", 0.0, Range::closed(-2.0, 2.0));
    t.follow_ball_y = f.number_or("follow_ball_y", 0.0, Range::closed(-2.0, 2.0));
    t.min_x_m = f.number_or("min_x_m", -hx, Range::closed(-hx, hx));
    t.max_x_m = f.number_or("max_x_m", hx, Range::closed(-hx, hx));
    if (t.min_x_m > t.max_x_m) throw f.error("min_x_m", "must not be larger than max_x_m");
    tasks.push_back(t);
  }
  return tasks;
}

}  // namespace

const char* situation_name(Situation situation) {
  switch (situation) {
    case Situation::kReadyOurKickoff:
      return "ready_our_kickoff";
    case Situation::kReadyTheirKickoff:
      return "ready_their_kickoff";
    case Situation::kPlaying:
      return "playing";
    case Situation::kPlayingOurKickoff:
      return "playing_our_kickoff";
  }
  return "playing";
}

Formation default_formation() {
  Formation f;
  const TaskSpec leader = post(Role::kLeader, 0.0, 0.0);
  const TaskSpec defender = following(Role::kDefender, -3.0, 0.34, 0.2, 0.3, -3.6, -1.2);
  const TaskSpec supporter = post(Role::kSupporter, -1.0, 0.8);
  f.situations[static_cast<int>(Situation::kReadyOurKickoff)] = {leader, post(Role::kDefender, -3.0, 0.34),
                                                                 post(Role::kPalang, -0.5, -2.6),
                                                                 post(Role::kHalfback, -1.8, 1.2)};
  f.situations[static_cast<int>(Situation::kReadyTheirKickoff)] = {leader, post(Role::kDefender, -3.0, 0.34),
                                                                   post(Role::kHalfback, -2.2, -0.64),
                                                                   post(Role::kForward, -1.2, 1.8)};
  f.situations[static_cast<int>(Situation::kPlaying)] = {
      leader, defender, supporter, following(Role::kForward, 1.2, -1.0, 0.4, 0.3, -0.5, 3.2)};
  f.situations[static_cast<int>(Situation::kPlayingOurKickoff)] = {leader, post(Role::kPalang, 2.02, -1.2),
                                                                   defender, supporter};
  return f;
}

std::string default_formation_file() { return util::config_path("team/formation.yaml"); }

namespace {

Formation read_formation(const config::YamlFile& file) {
  const Fields root = file.root();
  root.allow_only({"field", "travel", "hysteresis", "teammate_timeout_s", "palang_duration_s", "keeper",
                   "leader", "leader2", "situations"});
  Formation f = default_formation();
  read_field(root.optional_map("field"), &f.field);
  read_travel(root.optional_map("travel"), &f.travel);
  read_hysteresis(root.optional_map("hysteresis"), &f.hysteresis);
  f.teammate_timeout_s = root.number_or("teammate_timeout_s", f.teammate_timeout_s, Range::positive(600.0));
  f.palang_duration_s = root.number_or("palang_duration_s", f.palang_duration_s, Range::closed(0.0, 600.0));
  const double hx = f.field.half_length_m();
  const double hy = f.field.half_width_m();
  if (const auto k = root.optional_map("keeper")) {
    k->allow_only({"x_m", "follow_ball_y", "max_abs_y_m"});
    f.keeper.x_m = k->number_or("x_m", f.keeper.x_m, Range::closed(-hx, hx));
    f.keeper.follow_ball_y = k->number_or("follow_ball_y", f.keeper.follow_ball_y, Range::closed(0.0, 1.0));
    f.keeper.max_abs_y_m = k->number_or("max_abs_y_m", f.keeper.max_abs_y_m, Range::closed(0.0, hy));
  }
  if (const auto l = root.optional_map("leader")) {
    l->allow_only({"kickoff_our_x_m", "kickoff_their_x_m", "behind_ball_m"});
    f.leader.kickoff_our_x_m =
        l->number_or("kickoff_our_x_m", f.leader.kickoff_our_x_m, Range::closed(-hx, 0.0));
    f.leader.kickoff_their_x_m =
        l->number_or("kickoff_their_x_m", f.leader.kickoff_their_x_m, Range::closed(-hx, 0.0));
    f.leader.behind_ball_m = l->number_or("behind_ball_m", f.leader.behind_ball_m, Range::closed(0.0, 2.0));
  }
  if (const auto l = root.optional_map("leader2")) {
    l->allow_only({"ball_x_below_m", "hysteresis_m", "leader_beyond_ball_m", "behind_ball_m"});
    f.leader2.ball_x_below_m =
        l->number_or("ball_x_below_m", f.leader2.ball_x_below_m, Range::closed(-hx, hx));
    f.leader2.hysteresis_m = l->number_or("hysteresis_m", f.leader2.hysteresis_m, Range::closed(0.0, 2.0));
    f.leader2.leader_beyond_ball_m =
        l->number_or("leader_beyond_ball_m", f.leader2.leader_beyond_ball_m, Range::closed(0.0, 2.0));
    f.leader2.behind_ball_m = l->number_or("behind_ball_m", f.leader2.behind_ball_m, Range::closed(0.0, 3.0));
  }
  const Fields situations = root.map("situations");
  situations.allow_only({"ready_our_kickoff", "ready_their_kickoff", "playing", "playing_our_kickoff"});
  for (int s = 0; s < kNumSituations; ++s) {
    const char* key = situation_name(static_cast<Situation>(s));
    f.situations[s] = read_tasks(situations, key, f.field);
  }
  return f;
}

}  // namespace

Formation parse_formation(const std::string& text, const std::string& source) {
  return read_formation(config::YamlFile::parse(text, source));
}

Formation load_formation(const std::string& path) {
  return read_formation(config::YamlFile::load(path.empty() ? default_formation_file() : path));
}

}  // namespace naoloop::team
