// The formation: where the posts are in each situation of the game and how they follow the ball,
// how the ball roles are placed, and the parameters of the assignment (travel cost, hysteresis,
// timeouts). Read from config/team/formation.yaml.
//
// A situation's task list is in priority order (the keeper, always player 1, is not in it): with n
// field players available only its first n tasks are handed out. Leader2 is not listed: it is put
// right after the Leader while its rule holds (the MRL rule, see Leader2Rule).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "team/core/field_geometry.h"
#include "team/core/roles.h"
#include "team/core/travel_cost.h"

namespace naoloop::team {

enum class Situation { kReadyOurKickoff, kReadyTheirKickoff, kPlaying, kPlayingOurKickoff };
inline constexpr int kNumSituations = 4;
// "ready_our_kickoff", "ready_their_kickoff", "playing", "playing_our_kickoff" (the YAML keys).
const char* situation_name(Situation situation);

struct TaskSpec {
  Role role = Role::kNone;
  // Posts (Defender, Halfback, Forward, Palang): the post when the ball is at the centre, moved by
  // follow_ball_{x,y} times the ball position and clamped to [min_x_m, max_x_m] and the field.
  // Supporter: the offset from the ball, x along the field, y towards the middle of the field.
  // Leader: unused (placed by LeaderSpec).
  double x_m = 0.0, y_m = 0.0;
  double follow_ball_x = 0.0, follow_ball_y = 0.0;
  double min_x_m = -4.5, max_x_m = 4.5;
};

struct KeeperSpec {
  double x_m = -4.2;            // on the goal line, inside the goal area
  double follow_ball_y = 0.25;  // fraction of the ball's y
  double max_abs_y_m = 0.6;
};

struct LeaderSpec {
  double kickoff_our_x_m = -0.2;     // READY/SET on our kick-off: behind the ball at the centre
  double kickoff_their_x_m = -0.95;  // READY/SET on theirs: outside the centre circle
  double behind_ball_m = 0.2;        // PLAYING: this far behind the ball on the line to the opponent goal
};

// MRL: a second Leader while the ball is deep in our half and the Leader is beyond it (on the
// opponent's side of the ball, so it must walk round it), until the Leader is in front of the ball.
struct Leader2Rule {
  double ball_x_below_m = -1.5;  // starts below ball_x_below_m - hysteresis_m,
  double hysteresis_m = 0.3;     //   ends above ball_x_below_m + hysteresis_m
  double leader_beyond_ball_m =
      0.1;                     // starts when leader x > ball x + this, ends when leader x < ball x - this
  double behind_ball_m = 0.4;  // Leader2's place: this far from the ball towards our goal
};

struct HysteresisParameters {
  double leader_bonus_s = 2.0;        // the previous Leader's cost is lowered by this (MRL)
  double leader_bonus_ready_s = 1.0;  //   in READY/SET/INITIAL
  double task_bonus_s = 1.0;          // the previous holder of any other task
  double min_hold_s = 2.0;            // an assignment stays at least this long unless forced
  // Who is "the previous holder": true, the robot whose heard intention is that task's role (shared
  // by every robot that heard the same); false, the holder in this assigner's own last decision.
  bool bonus_from_intention = false;
};

struct Formation {
  FieldGeometry field;
  TravelCostParameters travel;
  HysteresisParameters hysteresis;
  KeeperSpec keeper;
  LeaderSpec leader;
  Leader2Rule leader2;
  double palang_duration_s = 15.0;  // playing_our_kickoff holds this long after our kick-off
  // A teammate not heard for longer is out of play. The budget allows a heartbeat of about 6 s per
  // robot; a timeout of three heartbeats keeps one or two lost messages from dropping a robot (each
  // drop changes the task list of the robots that missed it; measured in the team simulation, 8 s
  // halved the agreement at 10 % loss). Penalties reach everyone through the GameController at once.
  double teammate_timeout_s = 20.0;
  std::array<std::vector<TaskSpec>, kNumSituations> situations;

  const std::vector<TaskSpec>& tasks(Situation situation) const {
    return situations[static_cast<int>(situation)];
  }
};

// The built-in formation (the same as config/team/formation.yaml ships), for tests and tools.
Formation default_formation();

// Reads a formation file; "" reads config/team/formation.yaml. Throws util::InputError naming the
// file and the field: unknown keys, numbers out of range, a post outside the field, a list without
// exactly one Leader as its first task, GoalKeeper or Leader2 listed, more than four tasks.
Formation load_formation(const std::string& path = "");
// The same for YAML text; `source` names it in messages.
Formation parse_formation(const std::string& text, const std::string& source);
std::string default_formation_file();

}  // namespace naoloop::team
