#include "motion/walk/gyro_odometry.h"

#include <algorithm>
#include <cmath>

namespace naoloop::walk {
namespace {

double wrap_rad(double a) { return std::atan2(std::sin(a), std::cos(a)); }

bool finite(const WalkOdometry& o) {
  return std::isfinite(o.x_m) && std::isfinite(o.y_m) && std::isfinite(o.theta_rad);
}

}  // namespace

WalkOdometry GyroOdometry::update(const WalkOdometry& engine, const std::array<double, 3>& gyro_rad_s,
                                  double roll_rad, double pitch_rad, double dt_s, bool standing) {
  const double yaw_rate_rad_s =
      (gyro_rad_s[1] * std::sin(roll_rad) + gyro_rad_s[2] * std::cos(roll_rad)) / std::cos(pitch_rad);
  if (!finite(engine) || !std::isfinite(yaw_rate_rad_s) || !(dt_s >= 0.0) || !std::isfinite(dt_s))
    return pose_;
  if (!last_engine_) last_engine_ = engine;
  // The engine's step in its torso frame of the last cycle, put where the gyro says the torso faces.
  const double dx = engine.x_m - last_engine_->x_m, dy = engine.y_m - last_engine_->y_m;
  const double c = std::cos(last_engine_->theta_rad), s = std::sin(last_engine_->theta_rad);
  const double forward_m = parameters_.step_scale.forward * (c * dx + s * dy);
  const double left_m = parameters_.step_scale.left * (-s * dx + c * dy);
  const double cf = std::cos(pose_.theta_rad), sf = std::sin(pose_.theta_rad);
  pose_.x_m += cf * forward_m - sf * left_m;
  pose_.y_m += sf * forward_m + cf * left_m;
  if (standing) {
    const double k = std::min(1.0, dt_s / parameters_.bias_time_constant_s);
    bias_rad_s_ += k * (yaw_rate_rad_s - bias_rad_s_);
  }
  pose_.theta_rad = wrap_rad(pose_.theta_rad + (yaw_rate_rad_s - bias_rad_s_) * dt_s);
  last_engine_ = engine;
  return pose_;
}

WalkOdometry GyroOdometry::hold(const WalkOdometry& engine) {
  if (finite(engine)) last_engine_ = engine;
  return pose_;
}

}  // namespace naoloop::walk
