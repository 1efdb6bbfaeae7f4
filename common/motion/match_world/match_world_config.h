// The settings of one match world (match_world.h): who stands where, the ball, the physics.
//
// Field frame (the world's): origin at the centre spot, x towards the opponent goal, y left, z up; the
// floor is the plane z = 0 (the field is flat). Our team plays towards +x; a pose is the torso's
// place on the floor and its heading about z (0: facing +x).
// The SPL field (FACTS.md, rules 2025): 9 x 6 m inside the lines; the carpet with its border is
// 10.4 x 7.4 m. The ball (SPL rules; not in FACTS.md): 100 mm diameter, about 44 g, a hollow plastic
// ball (moment of inertia 2/3 m r^2).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "motion/physics/physics_config.h"

namespace naoloop::match_world {

inline constexpr int kMaxRobots = 5;  // of our team
inline constexpr double kFieldLengthM = 9.0;
inline constexpr double kFieldWidthM = 6.0;
inline constexpr double kCarpetLengthM = 10.4;
inline constexpr double kCarpetWidthM = 7.4;

struct FieldPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
};

enum class Opponents {
  kNone,
  kStatic,   // standing obstacles the size of a NAO, fixed to the floor
  kWalking,  // the same obstacles walking towards the ball (walking_opponents.h)
};

// "none", "static", "walking"; opponents_from_name throws util::InputError naming `field` otherwise.
const char* opponents_name(Opponents opponents);
Opponents opponents_from_name(const std::string& name, const std::string& field);

// The walkers of Opponents::kWalking (walking_opponents.h): a NAO's walk, stopping short of the ball.
struct WalkerParameters {
  double speed_m_s = 0.15;     // forward, facing the ball (0 < v <= 0.5)
  double turn_rad_s = 0.5;     // the most it turns (0 < w <= 3)
  double stop_short_m = 0.25;  // centre to the ball's centre where it stops (0..2; 0: it pushes the ball)
};

struct BallParameters {
  double diameter_m = 0.10;
  double mass_kg = 0.044;
  // MuJoCo's rolling friction (a length: the resisting torque is this times the normal force). A ball
  // rolling on the carpet decelerates by g mu_r / r / (1 + 2/3) = 0.8 m/s^2 with 0.0068 m: one rolled
  // at 2 m/s stops after about 2.5 m (measured: 2.8 m; README.md).
  double rolling_friction_m = 0.0068;
  double sliding_friction = 0.8;
};

struct MatchWorldConfig {
  std::vector<FieldPose> robots;  // our team, 1..kMaxRobots
  Opponents opponents = Opponents::kNone;
  // kStatic, kWalking (where they start); empty: our poses mirrored through the centre spot.
  std::vector<FieldPose> opponent_poses;
  WalkerParameters walkers;  // kWalking
  double ball_x_m = 0.0;     // the ball at rest on the floor here
  double ball_y_m = 0.0;
  BallParameters ball;
  // Cycle (LoLA's 12 ms), step, model files, sensor noise; its seed is the world's: robot k (0-based)
  // draws its noise from seed + k. The floor angles must be 0.
  physics::PhysicsConfig physics;
};

// Our team's kick-off poses for n robots (1..kMaxRobots): the goalkeeper on the goal line, then
// defenders and strikers in our half, everyone facing +x, at least 1 m apart.
std::vector<FieldPose> kickoff_poses(int robots);

// Throws util::InputError naming the field: no robot or more than kMaxRobots, a pose off the carpet or
// not finite, two players closer than 0.4 m (their bodies would overlap), a ball inside a player, bad
// ball parameters, a tilted floor, bad walker parameters (with kWalking).
void validate(const MatchWorldConfig& config);

// The opponents' poses of a config (empty for kNone); with kWalking where they start.
std::vector<FieldPose> opponent_poses_of(const MatchWorldConfig& config);

}  // namespace naoloop::match_world
