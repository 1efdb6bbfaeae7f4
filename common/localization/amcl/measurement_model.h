// The likelihood of a frame's percepts for one particle's pose.
//
// A percept (robot frame position r, covariance S_r; percepts/percept.h) placed by the pose
// (x, y, theta) is at f = (x, y) + R(theta) r in the field frame, with covariance S_f = R S_r R^T.
// It is associated with the nearest field feature of its type (association_grid.h), and
//   points (L, T, X, centre circle, penalty mark, goal post): e = f - feature, m^2 = e^T S_f^-1 e;
//     an intersection adds its orientation, (wrap(o_r + theta - o_feature) / s_o)^2, wrap by the
//     type's period (an X is the same under quarter turns);
//   lines: only the distance across the line counts (a line point's place along it is unknown):
//     n the unit normal from the nearest line point q to f, m^2 = (n^T (f - q))^2 / (n^T S_f n).
// Each percept contributes g = min(m^2, gate^2): beyond the gate a percept is an outlier (a false
// detection, a wrong association) and costs the same wherever it is. The log-likelihood is
// -exponent/2 sum(g) (the exponent tempers percepts that share an error, amcl_parameters.h); the fit of
// the frame, exp(-mean(g) / 2), untempered, is 1 for a perfect match and exp(-gate^2 / 2) for outliers
// only: Augmented MCL's measure (amcl.h).
#pragma once

#include <vector>

#include "localization/amcl/association_grid.h"
#include "localization/field/field_pose.h"
#include "localization/percepts/percept.h"

namespace naoloop::amcl {

// A percept's values that do not depend on the particle, computed once per frame.
struct PreparedPercept {
  field::FeatureType type;
  Eigen::Vector2d position_m;  // robot frame
  Eigen::Matrix2d covariance_m2;
  double orientation_rad;
  double orientation_information;  // 1 / s_o^2 (0 without orientation)
};
// Throws std::invalid_argument for a percept with a non-finite value or a covariance that is not
// positive definite.
std::vector<PreparedPercept> prepare(const std::vector<percepts::Percept>& percepts);

class MeasurementModel {
 public:
  MeasurementModel(const AssociationGrid& grid, double gate_sigma, double exponent)
      : grid_(grid), gate2_(gate_sigma * gate_sigma), exponent_(exponent) {}

  // sum(g) of the percepts for `pose`.
  double gated_sum(const field::FieldPose& pose, const std::vector<PreparedPercept>& percepts) const;
  double log_likelihood(double gated_sum) const { return -0.5 * exponent_ * gated_sum; }
  // exp(-gated_sum / (2 n)); 1 without percepts.
  double fit(double gated_sum, std::size_t percept_count) const;

 private:
  double squared_mahalanobis(const field::FieldPose& pose, const PreparedPercept& p) const;

  const AssociationGrid& grid_;
  double gate2_;
  double exponent_;
};

}  // namespace naoloop::amcl
