// KLD-sampling's bound on the particle count (Fox, "Adapting the sample size in particle filters
// through KLD-sampling", IJRR 2003): with k bins occupied, n particles bound the KL divergence between
// the sample-based and the true posterior by epsilon with probability 1 - delta when
//   n >= (k - 1) / (2 epsilon) * (1 - 2 / (9 (k - 1)) + sqrt(2 / (9 (k - 1))) z)^3,
// z the upper 1 - delta quantile of the standard normal (the Wilson-Hilferty approximation of the
// chi-square quantile). The bins: pose cells of bin_xy_m x bin_xy_m x bin_theta_rad.
#pragma once

#include <cstdint>

#include "localization/field/field_pose.h"

namespace naoloop::amcl {

// The bound for k occupied bins (1 for k <= 1).
double kld_particle_bound(int occupied_bins, double epsilon, double z);

// The bin of a pose.
std::int64_t kld_bin(const field::FieldPose& pose, double bin_xy_m, double bin_theta_rad);

}  // namespace naoloop::amcl
