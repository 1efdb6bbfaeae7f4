// Helpers shared by the match world's tests.
#pragma once

#include <cmath>
#include <string>

#include "motion/match_world/match_world.h"

namespace naoloop::match_world::testing {

inline MatchWorldConfig test_config(int robots) {
  const std::string source(NAOLOOP_SOURCE_DIR);
  MatchWorldConfig config;
  config.robots = kickoff_poses(robots);
  config.physics.urdf_path = source + "/config/robots/nao.urdf";
  config.physics.masses_path = source + "/config/robots/nao_masses.yaml";
  config.physics.servo_path = source + "/config/robots/nao_servo.yaml";
  config.physics.sensors_path = source + "/config/robots/nao_sensors.yaml";
  config.physics.seed = 7;
  return config;
}

inline int cycles_for(const MatchWorldConfig& config, double seconds) {
  return static_cast<int>(std::lround(seconds / config.physics.cycle_s));
}

inline double heading_rad(const physics::GroundTruth& truth) {
  const Eigen::Matrix3d R = truth.torso_in_world.linear();
  return std::atan2(R(1, 0), R(0, 0));
}

}  // namespace naoloop::match_world::testing
