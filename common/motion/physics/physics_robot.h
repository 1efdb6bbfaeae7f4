// A physics-simulated NAO (MuJoCo): the test rig behind the sensing service's physics backend.
//
// One seeded entry point, a fixed step: the robot is generated from the project's files
// (mjcf_generator.h), its 25 servos are stepped by ServoModel every physics step, and its sensors are
// read at the end of every robot cycle (sensor_model.h). Same config (seed) and the same command
// sequence give a bit-identical SensorFrame sequence.
//
// Frames (frames.h): torso x forward, y left, z up; world x forward along the initial heading, z up
// against gravity, origin on the floor under the initial torso.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <utility>

#include "motion/physics/frames.h"
#include "motion/physics/mjcf_generator.h"
#include "motion/physics/physics_config.h"
#include "motion/physics/servo_parameters.h"

namespace naoloop::physics {

class PhysicsRobot {
 public:
  // Builds the model from the config's files and puts the robot in the standing pose
  // (robot::standing_pose_rad()). Throws util::InputError on bad config files.
  explicit PhysicsRobot(const PhysicsConfig& config);
  ~PhysicsRobot();
  PhysicsRobot(const PhysicsRobot&) = delete;
  PhysicsRobot& operator=(const PhysicsRobot&) = delete;

  // Puts the robot on the floor at these joint angles, both soles flat on the floor, at rest. Also the
  // initial command (same angles, stiffness 1). Restarts the cycle count, the clock and the noise.
  void reset(const JointArray& joints_rad);
  // Applied from the next step_cycle(). Positions beyond a joint's range are clamped to it, stiffness to
  // 0..1; a value that is not finite keeps that joint's previous command.
  void set_command(const JointCommandFrame& command);
  void step_cycle();            // advances one robot cycle (cycle_s)
  SensorFrame sensors() const;  // readings at the end of the last cycle
  GroundTruth ground_truth() const;
  // External push on a body ("torso" or any moving link's name), world-frame force in newtons at the
  // body's centre of mass, for duration_s of simulated time from now. InputError for an unknown body.
  void push(const std::string& body, const Eigen::Vector3d& force_n, double duration_s);
  double total_mass_kg() const;
  const PhysicsConfig& config() const;

  // For tests and tools (the test rig's own view):
  const std::string& mjcf() const;                                            // the model it runs
  std::pair<double, double> joint_range_rad(const std::string& joint) const;  // as MuJoCo holds it
  JointArray true_joint_positions_rad() const;
  JointArray true_joint_velocities_rad_s() const;
  const ServoParameters& servo_parameters() const;
  double hip_yaw_pitch_mismatch_rad() const;  // RHipYawPitch - LHipYawPitch (the coupling's error)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace naoloop::physics
