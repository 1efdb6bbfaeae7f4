// The walk's motion as the robot's odometry reports it, in the robot frame of the previous step
// (field::FieldPose::delta_to): the true motion with a hidden forward scale error, a heading drift
// per metre walked, and white noise proportional to the motion (plus a floor while walking).
//   reported.x = true.x (1 + scale_error) + n_x,  reported.y = true.y + n_y,
//   reported.theta = true.theta + drift_rad_per_m |true.xy| + n_theta,
//   n_x, n_y ~ N(0, (trans_noise_per_m |true.xy|)^2),  n_theta ~ N(0, (rot_noise_per_rad |true.theta|
//   + rot_noise_per_m |true.xy|)^2).
// A kidnap is not in the odometry: the robot's feet did not walk it.
#pragma once

#include <cstdint>
#include <random>

#include "localization/field/field_pose.h"

namespace naoloop::percept_sim {

struct OdometryNoise {
  double scale_error = 0.03;        // hidden: the walk covers 3 % more than it reports
  double drift_rad_per_m = 0.02;    // hidden: heading drift
  double trans_noise_per_m = 0.05;  // one standard deviation per metre walked
  double rot_noise_per_rad = 0.05;
  double rot_noise_per_m = 0.02;
};

class OdometrySimulator {
 public:
  OdometrySimulator(const OdometryNoise& noise, std::uint64_t seed);
  field::FieldPose report(const field::FieldPose& true_delta);

 private:
  OdometryNoise noise_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace naoloop::percept_sim
