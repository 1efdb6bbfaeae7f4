// The kinematic world of the team simulation: five robots of ours, optionally five opponents, a
// ball, and the GameController (game_script.h). Field frame of common/team/core/team_state.h.
//
// Step by step from outside: each cycle the robots' decisions come in (from in-process TaskAssigners
// or from separate processes), step() moves everything by cycle_s, perception(player) is what that
// robot then measures about itself and the ball (noisy), game_info() what the GameController says.
//
// Robots walk towards their target with a speed limit (acceleration limited) and turn at most
// turn_speed_rad_s; a Leader (or Leader2) walks to the ball and, within kick_distance_m, kicks it
// towards the opponent goal; the first kick of our kick-off is a pass to the Palang holder's post,
// played when that robot is within 1.5 m of it, at the latest 6 s after the kick-off (a lead pass,
// before the defenders may come at 10 s). Opponents chase the ball (the closest one) and kick it towards our
// goal; the others keep a line. Penalised robots stand outside the side line; fallen robots do not move. The
// ball rolls with a constant deceleration, stops at the lines; a ball into a goal is a goal.
// Localisation: the measured pose is the true pose plus a slowly varying error (first-order Gauss-
// Markov, standard deviation localisation_std_m); the ball is seen within ball_range_m and
// ball_fov_rad of the heading, with noise ball_noise_std_m + ball_noise_per_m * distance.
// Deterministic for a seed.
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "team/core/formation.h"
#include "team/core/team_state.h"
#include "team/team_sim/game_script.h"

namespace naoloop::team_sim {

struct WorldConfig {
  std::uint64_t seed = 1;
  double cycle_s = 0.1;
  bool opponents = false;
  team::FieldGeometry field;
  double max_speed_mps = 0.22;
  double acceleration_mps2 = 0.3;
  double turn_speed_rad_s = 0.25;  // while walking; standing the NAO turns the same
  double localisation_std_m = 0.08;
  double localisation_correlation_s = 5.0;
  double ball_range_m = 3.5;
  double ball_fov_rad = 2.0;  // full angle
  double ball_noise_std_m = 0.03;
  double ball_noise_per_m = 0.03;
  double ball_deceleration_mps2 = 0.35;
  double kick_distance_m = 0.25;
  double kick_speed_mps = 2.2;
  double pass_speed_mps = 1.6;
  double kick_cooldown_s = 1.5;
  double pass_window_s = 15.0;  // after our kick-off the Leader passes to the Palang holder
  GameScript script = default_script(120.0);
};

// What a robot is doing, as its own decision says (player index 1..5; [0] unused).
struct RobotDecision {
  team::Role role = team::Role::kNone;
  team::Pose2 target;
};
using TeamDecisions = std::array<RobotDecision, 6>;

struct RobotTruth {
  team::Pose2 pose;
  double speed_mps = 0.0;
  bool penalised = false;
  bool fallen = false;
};

struct WorldTruth {                     // the test rig's only: never given to the robots
  std::array<RobotTruth, 6> ours;       // [1..5]
  std::array<RobotTruth, 6> opponents;  // [1..5], when WorldConfig::opponents
  double ball_x_m = 0.0, ball_y_m = 0.0, ball_vx_mps = 0.0, ball_vy_mps = 0.0;
  int goals_for = 0, goals_against = 0;
  int goalkeeper = 1;  // the goalkeeper the GameController names (GameControllerModel::goalkeeper)
  int kicks = 0, passes = 0;
  double last_kick_s = -1.0;  // when the ball was last kicked by anyone (-1: never)
};

class TeamWorld {
 public:
  explicit TeamWorld(WorldConfig config);

  // One cycle: the game controller advances, robots move towards their decisions, the ball rolls.
  void step(const TeamDecisions& decisions);
  // What `player` (1..5) measures of itself now: noisy pose with its std, its ball, fallen and
  // penalised; intention kNone, heard_age_s 0.
  team::TeammateState perception(int player) const;
  team::GameInfo game_info() const { return gc_.info(); }
  const GameControllerModel& game_controller() const { return gc_; }
  const WorldTruth& truth() const { return truth_; }
  const WorldConfig& config() const { return config_; }
  std::uint64_t cycle() const { return cycle_; }
  double time_s() const { return static_cast<double>(cycle_) * config_.cycle_s; }
  bool finished() const { return time_s() >= config_.script.duration_s - 1e-9; }

 private:
  void place_for_state();
  // The defending team may play the ball: 10 s after the kick-off or once the ball was kicked.
  bool kickoff_over() const;
  bool kicked_since_playing() const;
  void move_robot(RobotTruth& robot, const team::Pose2& target, double speed_scale);
  void step_ours(const TeamDecisions& decisions);
  void step_opponents();
  void step_ball(bool* goal_for_us, bool* goal_for_them);
  void update_perception();

  WorldConfig config_;
  GameControllerModel gc_;
  WorldTruth truth_;
  std::uint64_t cycle_ = 0;
  std::mt19937_64 rng_;
  std::array<team::Pose2, 6> localisation_error_{};
  std::array<team::TeammateState, 6> perceived_{};
  std::array<double, 6> ball_last_seen_s_{};
  double last_our_kick_s_ = -1e9;
  double last_their_kick_s_ = -1e9;
};

}  // namespace naoloop::team_sim
