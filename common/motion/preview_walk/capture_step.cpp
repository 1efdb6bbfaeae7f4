#include "motion/preview_walk/capture_step.h"

#include <cmath>
#include <stdexcept>

#include "motion/preview_walk/cart_table.h"

namespace naoloop::preview_walk {

Eigen::Vector2d predicted_capture_point_m(const CoMState2d& com, const Eigen::Vector2d& zmp_m, double time_s,
                                          double com_height_m) {
  const double w = std::sqrt(kGravity_m_s2 / com_height_m);
  const Eigen::Vector2d now = com.position_m + com.velocity_mps / w;
  return zmp_m + (now - zmp_m) * std::exp(w * time_s);
}

Eigen::Vector2d adjusted_foot_m(const Eigen::Vector2d& planned_foot_m, const CoMState2d& planned,
                                const CoMState2d& measured, const Eigen::Vector2d& support_zmp_m,
                                double time_to_touchdown_s, double com_height_m, double max_shift_m) {
  if (!std::isfinite(time_to_touchdown_s) || time_to_touchdown_s < 0.0)
    throw std::invalid_argument("capture step: time_to_touchdown_s must be a finite number >= 0");
  if (!std::isfinite(com_height_m) || com_height_m <= 0.0)
    throw std::invalid_argument("capture step: com_height_m must be a positive number");
  if (!std::isfinite(max_shift_m) || max_shift_m < 0.0)
    throw std::invalid_argument("capture step: max_shift_m must be a finite number >= 0");
  const Eigen::Vector2d deviation =
      predicted_capture_point_m(measured, support_zmp_m, time_to_touchdown_s, com_height_m) -
      predicted_capture_point_m(planned, support_zmp_m, time_to_touchdown_s, com_height_m);
  if (!deviation.allFinite()) throw std::invalid_argument("capture step: a CoM state is not finite");
  const double length = deviation.norm();
  return planned_foot_m + (length > max_shift_m ? deviation * (max_shift_m / length) : deviation);
}

}  // namespace naoloop::preview_walk
