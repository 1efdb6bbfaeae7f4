#include "motion/physics/sensor_model.h"

#include <algorithm>
#include <cmath>

namespace naoloop::physics {

SensorModel::SensorModel(SensorParameters sensors, ServoParameters servo, bool noise)
    : sensors_(std::move(sensors)),
      servo_(std::move(servo)),
      noise_(noise),
      filter_(sensors_.angle_filter_time_constant_s) {}

double SensorModel::noise(double sigma) {
  if (!noise_ || sigma <= 0.0) return 0.0;
  // Box-Muller from two uniform draws: the same numbers on every standard library (unlike
  // std::normal_distribution, whose algorithm is implementation-defined).
  constexpr double kTwoPi = 6.283185307179586;
  const double scale = 1.0 / 18446744073709551616.0;  // 2^-64
  const double u1 = (static_cast<double>(generator_()) + 0.5) * scale;
  const double u2 = (static_cast<double>(generator_()) + 0.5) * scale;
  return sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

SensorFrame SensorModel::reset(std::uint64_t seed, const TrueReadings& readings) {
  generator_.seed(seed);
  temperature_c_.fill(servo_.temperature.ambient_c);
  return measure(readings, 0.0, true);
}

SensorFrame SensorModel::update(const TrueReadings& readings, double dt_s) {
  return measure(readings, dt_s, false);
}

SensorFrame SensorModel::measure(const TrueReadings& readings, double dt_s, bool first) {
  SensorFrame frame;
  const double step_rad = 2.0 * 3.14159265358979323846 / std::ldexp(1.0, sensors_.encoder_bits);
  const MotorTemperature& thermal = servo_.temperature;
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
    const double q = readings.position_rad[i] + noise(sensors_.encoder_noise_rad);
    frame.position_rad[i] = std::round(q / step_rad) * step_rad;
    frame.stiffness[i] = readings.stiffness[i];
    frame.current_a[i] = std::abs(readings.torque_nm[i]) / servo_.joints[i].torque_per_ampere_nm_per_a;
    const double target_c =
        thermal.ambient_c + thermal.rise_k_per_a2 * frame.current_a[i] * frame.current_a[i];
    temperature_c_[i] += (target_c - temperature_c_[i]) * std::min(1.0, dt_s / thermal.time_constant_s);
    frame.temperature_c[i] = temperature_c_[i];
  }
  for (int axis = 0; axis < 3; ++axis) {
    frame.gyro_rad_s[axis] = readings.gyro_rad_s[axis] + noise(sensors_.gyro_noise_rad_s);
    frame.accel_m_s2[axis] = readings.accel_m_s2[axis] + noise(sensors_.accel_noise_m_s2);
  }
  if (first) {
    filter_.reset(frame.accel_m_s2);
  } else {
    filter_.update(frame.gyro_rad_s, frame.accel_m_s2, dt_s);
  }
  frame.torso_roll_rad = filter_.roll_rad();
  frame.torso_pitch_rad = filter_.pitch_rad();
  for (std::size_t i = 0; i < 8; ++i) {
    frame.fsr_kg[i] = std::max(0.0, readings.fsr_kg[i] + noise(sensors_.fsr_noise_kg));
  }
  return frame;
}

}  // namespace naoloop::physics
