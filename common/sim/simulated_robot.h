// A simulated NAO standing on the calibration template: the robot side of the test rig.
//
// REQUIRES: nothing (a seed and a noise model).
// PROVIDES: joint readings and inertial readings once per motion cycle, as a real NAO's would be:
//   measured joint = true angle - hidden offset + encoder noise, quantised to the 12-bit encoder;
//   inertial torso angles = true angles + hidden bias + noise; gyro and accelerometer with noise
//   and bias. The hidden offsets stay inside this class: nothing publishes them.
// Frames: torso frame x forward, y left, z up; angles in radians, rates in rad/s.
#pragma once

#include <array>
#include <cstdint>
#include <random>

#include "robot/nao_joints.h"

namespace naoloop::sim {

struct SensorNoiseModel {
  double encoder_resolution_rad = 2.0 * 3.14159265358979323846 / 4096.0;  // 12-bit magnetic encoder
  double encoder_noise_rad = 0.0003;         // white noise before quantisation (about 0.02 deg)
  double imu_angle_noise_rad = 0.0015;       // filtered torso angle noise (about 0.09 deg)
  double imu_angle_bias_max_rad = 0.0087;    // hidden bias drawn in +-0.5 deg
  double gyro_noise_rad_s = 0.004;
  double gyro_bias_max_rad_s = 0.01;
  double accel_noise_m_s2 = 0.03;
  double joint_offset_max_rad = 0.052;       // hidden joint offsets drawn in +-3 deg
};

struct JointReading {
  std::array<double, robot::kNumJoints> position_rad{};
  std::array<double, robot::kNumJoints> commanded_rad{};
  std::array<float, robot::kNumJoints> current_a{};
  std::array<float, robot::kNumJoints> temperature_c{};
  bool moving = false;
};

struct InertialReading {
  double torso_roll_rad = 0.0;
  double torso_pitch_rad = 0.0;
  std::array<double, 3> gyro_rad_s{};
  std::array<double, 3> accel_m_s2{};
};

class SimulatedRobot {
 public:
  SimulatedRobot(std::uint64_t seed, const SensorNoiseModel& noise = {});

  // Advances the simulation by one motion cycle of `dt_s` seconds.
  void step(double dt_s);

  JointReading read_joints();
  InertialReading read_inertial();

  // The true joint angles (test rig only: used by the simulator's own physics and tests).
  const std::array<double, robot::kNumJoints>& true_joint_angles_rad() const { return true_rad_; }

 private:
  double gaussian(double sigma) { return sigma * normal_(rng_); }

  SensorNoiseModel noise_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::array<double, robot::kNumJoints> true_rad_{};
  std::array<double, robot::kNumJoints> commanded_rad_{};
  std::array<double, robot::kNumJoints> hidden_offset_rad_{};
  std::array<double, 2> hidden_imu_bias_rad_{};
  std::array<double, 3> hidden_gyro_bias_rad_s_{};
  std::array<double, robot::kNumJoints> temperature_c_{};
  double time_s_ = 0.0;
};

}  // namespace naoloop::sim
