// What the team knows: a robot's own state as it tells it (or as heard from a teammate) and the
// game as the GameController tells it.
//
// Field frame (used by every pose and point of common/team/core and common/team/team_sim): origin at the
// centre of the field, x towards the opponent goal, y to the left seen from our goal, z up; metres; angles
// counter-clockwise from +x in radians.
#pragma once

#include "team/core/roles.h"

namespace naoloop::team {

struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double theta_rad = 0.0;
};

inline constexpr int kMaxPlayers = 5;  // players 1..5; player 1 is the goalkeeper

struct TeammateState {  // what one robot says about itself (heard or own)
  int player = 0;       // 1..5 (1 = goalkeeper)
  Pose2 pose;
  double pose_std_m = 0;  // localisation uncertainty (one standard deviation of the position)
  bool ball_seen = false;
  double ball_x_m = 0, ball_y_m = 0;  // the robot's ball estimate, field frame
  double ball_age_s = 1e9;            // time since the ball was last seen, when the state was made
  bool fallen = false, penalised = false;
  Role intention = Role::kNone;  // what it is doing now (its last decision)
  double heard_age_s = 0;        // how long ago it was heard (0 for itself)
};

struct GameInfo {
  GameState state = GameState::kInitial;
  bool our_kickoff = false;         // the kicking team of the current (or next) kick-off is ours
  double secs_since_playing = 0.0;  // since the last change to PLAYING (0 outside PLAYING)
  bool set_play_active = false;     // a set play other than the kick-off (free kick, corner, ...)
};

}  // namespace naoloop::team
