// The walking opponents of a match world (Opponents::kWalking): simple walkers, the moving obstacles
// of a test world, not players. They are part of the simulator: they read the ball's true position.
//
// Frames: match_world_config.h's field frame; a walker's pose is its body's place on the floor and its
// heading about z (0: facing +x). The opponents defend the goal at +x.
//
// Each walker, every physics step of dt_s, in index order (the later ones see the earlier ones'
// new places):
//   1. turns towards the ball's ground point by at most turn_rad_s * dt_s;
//   2. walks forward along its new heading by
//        min(speed_m_s * max(0, cos(e)) * dt_s, d - stop_short_m)   (0 when negative)
//      where e is the heading error left after the turn and d the distance from its centre to the
//      ball's: full speed when facing the ball, none while the ball is 90 deg or more off, and it
//      stops stop_short_m before the ball, so walkers crowd the ball rather than stand on it;
//   3. does not take that step when it would end within kMinWalkerSpacingM of another walker, or
//      go from the carpet (kCarpetLengthM x kCarpetWidthM, less kWalkerMarginM) off it, or from
//      outside its own goal area into it (x >= kFieldLengthM / 2 - kGoalAreaLengthM, |y| <=
//      kGoalAreaWidthM / 2, the goal behind it included): it waits there, still turning. It does not
//      go round: with the ball in its goal area it waits at the area's edge. A walker that starts
//      in its goal area (the mirror of our goalkeeper) walks out of it and does not come back.
// Two walkers coming side by side hold each other kMinWalkerSpacingM apart a little short of their
// stops (each waits for the other); they crowd the ball all the same. They do not see our robots: a robot in
// the way is pushed (the walker's pose is set, it always wins). No wall time, no randomness: the same start
// and the same ball give the same walk.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "motion/match_world/match_world_config.h"

namespace naoloop::match_world {

inline constexpr double kMinWalkerSpacingM = 0.4;  // centre to centre (their bodies are 0.30 m wide)
inline constexpr double kWalkerMarginM = 0.2;      // from the carpet's edge
inline constexpr double kGoalAreaLengthM = 0.6;    // SPL rules 2025 (FACTS.md, config/field)
inline constexpr double kGoalAreaWidthM = 2.2;

class WalkingOpponents {
 public:
  // The walkers at their start poses; `parameters` as validated by validate(MatchWorldConfig).
  WalkingOpponents(std::vector<FieldPose> start, const WalkerParameters& parameters);

  void reset();  // back to the start poses
  // One step of dt_s towards the ball's ground point (field frame).
  void step(const Eigen::Vector2d& ball_m, double dt_s);
  const std::vector<FieldPose>& poses() const { return poses_; }

 private:
  void step_one(std::size_t k, const Eigen::Vector2d& ball_m, double dt_s);
  bool may_stand_at(std::size_t k, const FieldPose& from, double x_m, double y_m) const;

  std::vector<FieldPose> start_, poses_;
  WalkerParameters parameters_;
};

// Inside the opponents' own goal area (at +x), the area's lines included.
bool in_own_goal_area(double x_m, double y_m);

}  // namespace naoloop::match_world
