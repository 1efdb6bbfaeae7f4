// Helpers shared by the physics tests.
#pragma once

#include <cmath>
#include <string>

#include "motion/physics/physics_robot.h"
#include "platform/robot/nao_joints.h"

namespace naoloop::physics::testing {

inline std::string source_path(const std::string& relative) {
  return std::string(NAOLOOP_SOURCE_DIR) + "/" + relative;
}

inline PhysicsConfig test_config() {
  PhysicsConfig config;
  config.urdf_path = source_path("config/robots/nao.urdf");
  config.masses_path = source_path("config/robots/nao_masses.yaml");
  config.servo_path = source_path("config/robots/nao_servo.yaml");
  config.sensors_path = source_path("config/robots/nao_sensors.yaml");
  return config;
}

inline JointCommandFrame hold(const JointArray& position_rad, double stiffness) {
  JointCommandFrame command;
  command.position_rad = position_rad;
  command.stiffness.fill(stiffness);
  return command;
}

inline int cycles_for(const PhysicsConfig& config, double seconds) {
  return static_cast<int>(std::lround(seconds / config.cycle_s));
}

// Angle between the torso's z axis and the world's z axis.
inline double torso_tilt_rad(const GroundTruth& truth) {
  return std::acos(std::clamp(truth.torso_in_world.linear()(2, 2), -1.0, 1.0));
}

}  // namespace naoloop::physics::testing
