#include "sim/simulated_robot.h"

#include <cmath>

namespace naoloop::sim {
namespace {

constexpr double kGravity_m_s2 = 9.80665;

}  // namespace

SimulatedRobot::SimulatedRobot(std::uint64_t seed, const SensorNoiseModel& noise) : noise_(noise), rng_(seed) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  true_rad_ = robot::standing_pose_rad();
  commanded_rad_ = true_rad_;
  for (double& offset : hidden_offset_rad_) offset = noise_.joint_offset_max_rad * uniform(rng_);
  for (double& bias : hidden_imu_bias_rad_) bias = noise_.imu_angle_bias_max_rad * uniform(rng_);
  for (double& bias : hidden_gyro_bias_rad_s_) bias = noise_.gyro_bias_max_rad_s * uniform(rng_);
  for (double& t : temperature_c_) t = 32.0 + 6.0 * (0.5 + 0.5 * uniform(rng_));
}

void SimulatedRobot::step(double dt_s) {
  time_s_ += dt_s;
  // Standing still: motors warm slowly towards 45 C.
  for (double& t : temperature_c_) t += (45.0 - t) * dt_s / 600.0;
}

JointReading SimulatedRobot::read_joints() {
  JointReading out;
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
    const double raw = true_rad_[i] - hidden_offset_rad_[i] + gaussian(noise_.encoder_noise_rad);
    out.position_rad[i] = std::round(raw / noise_.encoder_resolution_rad) * noise_.encoder_resolution_rad;
    out.commanded_rad[i] = commanded_rad_[i];
    // Holding torque against gravity in the legs; little elsewhere.
    const bool leg = i >= robot::index(robot::Joint::kLHipYawPitch) && i <= robot::index(robot::Joint::kRAnkleRoll);
    out.current_a[i] = static_cast<float>((leg ? 0.25 : 0.05) + std::abs(gaussian(0.01)));
    out.temperature_c[i] = static_cast<float>(temperature_c_[i]);
  }
  out.moving = false;
  return out;
}

InertialReading SimulatedRobot::read_inertial() {
  // Standing upright: the torso's true orientation is level, the body at rest.
  const double roll = 0.0;
  const double pitch = 0.0;
  InertialReading out;
  out.torso_roll_rad = roll + hidden_imu_bias_rad_[0] + gaussian(noise_.imu_angle_noise_rad);
  out.torso_pitch_rad = pitch + hidden_imu_bias_rad_[1] + gaussian(noise_.imu_angle_noise_rad);
  for (std::size_t k = 0; k < 3; ++k) {
    out.gyro_rad_s[k] = hidden_gyro_bias_rad_s_[k] + gaussian(noise_.gyro_noise_rad_s);
  }
  // Specific force of a body at rest, in the torso frame: gravity's reaction rotated by roll, pitch.
  out.accel_m_s2[0] = -kGravity_m_s2 * std::sin(pitch) + gaussian(noise_.accel_noise_m_s2);
  out.accel_m_s2[1] = kGravity_m_s2 * std::sin(roll) * std::cos(pitch) + gaussian(noise_.accel_noise_m_s2);
  out.accel_m_s2[2] = kGravity_m_s2 * std::cos(roll) * std::cos(pitch) + gaussian(noise_.accel_noise_m_s2);
  return out;
}

}  // namespace naoloop::sim
