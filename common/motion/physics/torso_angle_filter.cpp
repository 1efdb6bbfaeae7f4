#include "motion/physics/torso_angle_filter.h"

#include <cmath>

namespace naoloop::physics {
namespace {

void angles_from_gravity(const std::array<double, 3>& f, double& roll_rad, double& pitch_rad) {
  roll_rad = std::atan2(f[1], f[2]);
  pitch_rad = std::atan2(-f[0], std::sqrt(f[1] * f[1] + f[2] * f[2]));
}

}  // namespace

void TorsoAngleFilter::reset(const std::array<double, 3>& accel_m_s2) {
  angles_from_gravity(accel_m_s2, roll_rad_, pitch_rad_);
}

void TorsoAngleFilter::update(const std::array<double, 3>& gyro_rad_s,
                              const std::array<double, 3>& accel_m_s2, double dt_s) {
  const double sin_roll = std::sin(roll_rad_), cos_roll = std::cos(roll_rad_);
  const double roll_rate =
      gyro_rad_s[0] + (gyro_rad_s[1] * sin_roll + gyro_rad_s[2] * cos_roll) * std::tan(pitch_rad_);
  const double pitch_rate = gyro_rad_s[1] * cos_roll - gyro_rad_s[2] * sin_roll;
  double roll_acc = 0.0, pitch_acc = 0.0;
  angles_from_gravity(accel_m_s2, roll_acc, pitch_acc);
  const double a = time_constant_s_ / (time_constant_s_ + dt_s);
  roll_rad_ = a * (roll_rad_ + roll_rate * dt_s) + (1.0 - a) * roll_acc;
  pitch_rad_ = a * (pitch_rad_ + pitch_rate * dt_s) + (1.0 - a) * pitch_acc;
}

}  // namespace naoloop::physics
