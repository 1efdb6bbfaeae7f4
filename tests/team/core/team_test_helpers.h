// Small builders for the team tests: a robot's state at a pose, and a game.
#pragma once

#include "team/core/team_state.h"

namespace naoloop::team::testing {

inline TeammateState robot_at(int player, double x_m, double y_m, double theta_rad = 0.0) {
  TeammateState s;
  s.player = player;
  s.pose = {x_m, y_m, theta_rad};
  s.pose_std_m = 0.05;
  return s;
}

inline TeammateState seeing_ball(TeammateState s, double ball_x_m, double ball_y_m) {
  s.ball_seen = true;
  s.ball_x_m = ball_x_m;
  s.ball_y_m = ball_y_m;
  s.ball_age_s = 0.0;
  return s;
}

inline GameInfo playing(double secs_since_playing = 60.0, bool our_kickoff = false) {
  GameInfo g;
  g.state = GameState::kPlaying;
  g.our_kickoff = our_kickoff;
  g.secs_since_playing = secs_since_playing;
  return g;
}

inline GameInfo ready(bool our_kickoff) {
  GameInfo g;
  g.state = GameState::kReady;
  g.our_kickoff = our_kickoff;
  return g;
}

}  // namespace naoloop::team::testing
