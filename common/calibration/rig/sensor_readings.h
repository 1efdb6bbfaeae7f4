// What a NAO's sensors report each motion cycle, and the noise model of the simulated ones.
// Frames: torso frame x forward, y left, z up; angles in radians, rates in rad/s.
#pragma once

#include <array>
#include <cstdint>

#include "platform/robot/nao_joints.h"

namespace naoloop::rig {

struct SensorNoiseModel {
  double encoder_resolution_rad = 2.0 * 3.14159265358979323846 / 4096.0;  // 12-bit magnetic encoder
  double encoder_noise_rad = 0.0003;    // white noise before quantisation (about 0.02 deg)
  double imu_angle_noise_rad = 0.0015;  // filtered torso angle noise (about 0.09 deg)
  double gyro_noise_rad_s = 0.004;
  double gyro_bias_max_rad_s = 0.01;
  double accel_noise_m_s2 = 0.03;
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

}  // namespace naoloop::rig
