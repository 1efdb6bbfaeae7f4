#include "motion/preview_walk/swing_trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace naoloop::preview_walk {

void check_swing(const Swing& swing) {
  if (!std::isfinite(swing.lift_off_s) || !std::isfinite(swing.touchdown_s))
    throw std::invalid_argument("swing: lift_off_s and touchdown_s must be finite");
  if (swing.touchdown_s <= swing.lift_off_s)
    throw std::invalid_argument("swing: touchdown_s must come after lift_off_s");
  if (!std::isfinite(swing.height_m) || swing.height_m < 0.0)
    throw std::invalid_argument("swing: height_m must be a finite number >= 0");
  if (!swing.from.position_m.allFinite() || !swing.to.position_m.allFinite() ||
      !std::isfinite(swing.from.yaw_rad) || !std::isfinite(swing.to.yaw_rad))
    throw std::invalid_argument("swing: the from and to poses must be finite");
  if (!(swing.linear_share >= 0.0 && swing.linear_share < 1.0))
    throw std::invalid_argument("swing: linear_share must be in [0, 1)");
}

FootPose swing_foot_at(const Swing& swing, double t_s) {
  const double s = std::clamp((t_s - swing.lift_off_s) / (swing.touchdown_s - swing.lift_off_s), 0.0, 1.0);
  const double l = swing.linear_share;
  const double q = l * s + (1.0 - l) * s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
  const double rise = 64.0 * std::pow(s * (1.0 - s), 3);
  FootPose pose;
  pose.position_m = swing.from.position_m + (swing.to.position_m - swing.from.position_m) * q;
  pose.position_m.z() += swing.height_m * rise;
  pose.yaw_rad = swing.from.yaw_rad + (swing.to.yaw_rad - swing.from.yaw_rad) * q;
  return pose;
}

}  // namespace naoloop::preview_walk
