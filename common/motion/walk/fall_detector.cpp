#include "motion/walk/fall_detector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace naoloop::walk {

FallDetector::FallDetector(const FallDetectorParameters& parameters) : parameters_(parameters) {
  const auto& p = parameters;
  if (!(p.upright_tilt_rad > 0.0 && p.upright_tilt_rad < p.fallen_tilt_rad && p.fallen_tilt_rad < M_PI / 2))
    throw std::invalid_argument("FallDetector: need 0 < upright_tilt_rad < fallen_tilt_rad < pi/2");
  if (!(p.fallen_after_s >= 0.0 && p.upright_after_s >= 0.0))
    throw std::invalid_argument("FallDetector: the times must be >= 0");
}

bool FallDetector::update(double roll_rad, double pitch_rad, double dt_s) {
  if (!std::isfinite(roll_rad) || !std::isfinite(pitch_rad) || !std::isfinite(dt_s) || dt_s < 0.0)
    return fallen_;
  const double tilt_rad = std::acos(std::clamp(std::cos(roll_rad) * std::cos(pitch_rad), -1.0, 1.0));
  const bool says_other =
      fallen_ ? tilt_rad < parameters_.upright_tilt_rad : tilt_rad > parameters_.fallen_tilt_rad;
  beyond_s_ = says_other ? beyond_s_ + dt_s : 0.0;
  const double needed_s = fallen_ ? parameters_.upright_after_s : parameters_.fallen_after_s;
  if (says_other && beyond_s_ >= needed_s - 1e-9) {
    fallen_ = !fallen_;
    falls_ += fallen_ ? 1 : 0;
    beyond_s_ = 0.0;
  }
  return fallen_;
}

}  // namespace naoloop::walk
