// The match world's MJCF: N NAOs (common/motion/physics's generator, one name prefix each), the ball,
// the opponents (standing or walking), on the field's floor.
//
// Names: our robot k (0-based) is "r<k+1>/" ("r1/torso", "r1/HeadYaw"); the ball body and geom "ball"
// (free joint "ball_root"); opponent k the body "o<k+1>": static (kStatic), or a mocap body whose
// pose the world sets every physics step (kWalking).
// Who touches whom (MuJoCo: two geoms touch when contype of one & conaffinity of the other): bit 0 the
// floor, bit 1 the ball, bit 2 the opponents, bit 3 + k our robot k. Robot k's geoms have contype
// bit 3 + k and an affinity for everything but its own bit, so robots touch the floor, the ball, the
// opponents and each other, never themselves (the single robot's model does not collide its links
// either). The ball touches everything; the opponents touch the ball and our robots.
#pragma once

#include <string>

#include "motion/match_world/match_world_config.h"

namespace naoloop::match_world {

inline constexpr const char* kBallBody = "ball";
inline constexpr const char* kBallJoint = "ball_root";

std::string robot_prefix(int robot);  // "r1/" for robot 0

// Loads the config's model files; util::InputError as physics::generate_mjcf.
std::string generate_world_mjcf(const MatchWorldConfig& config);

}  // namespace naoloop::match_world
