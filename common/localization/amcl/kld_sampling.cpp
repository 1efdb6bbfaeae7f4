#include "localization/amcl/kld_sampling.h"

#include <cmath>

namespace naoloop::amcl {

double kld_particle_bound(int occupied_bins, double epsilon, double z) {
  if (occupied_bins <= 1) return 1.0;
  const double k1 = occupied_bins - 1.0;
  const double a = 2.0 / (9.0 * k1);
  const double b = 1.0 - a + std::sqrt(a) * z;
  return k1 / (2.0 * epsilon) * b * b * b;
}

std::int64_t kld_bin(const field::FieldPose& pose, double bin_xy_m, double bin_theta_rad) {
  const auto ix = static_cast<std::int64_t>(std::floor(pose.x_m / bin_xy_m)) + (1 << 15);
  const auto iy = static_cast<std::int64_t>(std::floor(pose.y_m / bin_xy_m)) + (1 << 15);
  const auto it = static_cast<std::int64_t>(std::floor((pose.theta_rad + field::kPi) / bin_theta_rad));
  return (ix << 32) | (iy << 12) | (it & 0xfff);
}

}  // namespace naoloop::amcl
