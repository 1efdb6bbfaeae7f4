#include "localization/amcl/measurement_model.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace naoloop::amcl {

std::vector<PreparedPercept> prepare(const std::vector<percepts::Percept>& percepts) {
  std::vector<PreparedPercept> out;
  out.reserve(percepts.size());
  for (const percepts::Percept& p : percepts) {
    if (!p.position_m.allFinite() || !p.covariance_m2.allFinite() || !std::isfinite(p.orientation_rad) ||
        !std::isfinite(p.orientation_stddev_rad)) {
      throw std::invalid_argument(std::string("percept of a ") + field::feature_name(p.type) +
                                  ": a value is not finite");
    }
    const Eigen::Matrix2d& s = p.covariance_m2;
    if (!(s(0, 0) > 0.0 && s.determinant() > 0.0) ||
        std::abs(s(0, 1) - s(1, 0)) > 1e-9 * (s(0, 0) + s(1, 1))) {
      throw std::invalid_argument(std::string("percept of a ") + field::feature_name(p.type) +
                                  ": its covariance is not symmetric positive definite");
    }
    PreparedPercept q{p.type, p.position_m, s, p.orientation_rad, 0.0};
    if (field::has_orientation(p.type) && p.orientation_stddev_rad > 0.0) {
      q.orientation_information = 1.0 / (p.orientation_stddev_rad * p.orientation_stddev_rad);
    }
    out.push_back(q);
  }
  return out;
}

double MeasurementModel::squared_mahalanobis(const field::FieldPose& pose, const PreparedPercept& p) const {
  const double c = std::cos(pose.theta_rad), s = std::sin(pose.theta_rad);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  const Eigen::Vector2d f = pose.position_m() + r * p.position_m;
  const Eigen::Matrix2d sigma = r * p.covariance_m2 * r.transpose();
  if (p.type == field::FeatureType::kLine) {
    const Eigen::Vector2d q = grid_.nearest_line_point(f);
    const Eigen::Vector2d e = f - q;
    const double distance = e.norm();
    if (distance < 1e-12) return 0.0;
    const Eigen::Vector2d n = e / distance;
    return distance * distance / n.dot(sigma * n);
  }
  const field::FieldPoint& feature = grid_.nearest_point(p.type, f);
  const Eigen::Vector2d e = f - feature.position_m;
  double m2 = e.dot(sigma.inverse() * e);
  if (p.orientation_information > 0.0) {
    const double period = field::orientation_period_rad(p.type);
    const double de = std::remainder(p.orientation_rad + pose.theta_rad - feature.orientation_rad, period);
    m2 += de * de * p.orientation_information;
  }
  return m2;
}

double MeasurementModel::gated_sum(const field::FieldPose& pose,
                                   const std::vector<PreparedPercept>& percepts) const {
  double sum = 0.0;
  for (const PreparedPercept& p : percepts) sum += std::min(squared_mahalanobis(pose, p), gate2_);
  return sum;
}

double MeasurementModel::fit(double gated_sum, std::size_t percept_count) const {
  if (percept_count == 0) return 1.0;
  return std::exp(-0.5 * gated_sum / static_cast<double>(percept_count));
}

}  // namespace naoloop::amcl
