#include "localization/percept_sim/odometry_sim.h"

#include <cmath>

namespace naoloop::percept_sim {

OdometrySimulator::OdometrySimulator(const OdometryNoise& noise, std::uint64_t seed)
    : noise_(noise), rng_(seed) {}

field::FieldPose OdometrySimulator::report(const field::FieldPose& d) {
  const double walked_m = std::hypot(d.x_m, d.y_m);
  const double trans_sd = noise_.trans_noise_per_m * walked_m;
  const double rot_sd = noise_.rot_noise_per_rad * std::abs(d.theta_rad) + noise_.rot_noise_per_m * walked_m;
  field::FieldPose r;
  r.x_m = d.x_m * (1.0 + noise_.scale_error) + trans_sd * normal_(rng_);
  r.y_m = d.y_m + trans_sd * normal_(rng_);
  r.theta_rad = d.theta_rad + noise_.drift_rad_per_m * walked_m + rot_sd * normal_(rng_);
  return r;
}

}  // namespace naoloop::percept_sim
