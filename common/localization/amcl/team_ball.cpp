#include "localization/amcl/team_ball.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

namespace naoloop::amcl {
namespace {

bool positive_definite(const Eigen::Matrix2d& m) {
  return m.allFinite() && std::abs(m(0, 1) - m(1, 0)) <= 1e-9 * (1.0 + m.cwiseAbs().maxCoeff()) &&
         m(0, 0) > 0.0 && m.determinant() > 0.0;
}

}  // namespace

void check_ball_sighting(const BallSighting& b) {
  if (!b.own_robot_m.allFinite() || !b.team_field_m.allFinite()) {
    throw std::invalid_argument("amcl: a ball sighting with a position that is not finite");
  }
  if (!positive_definite(b.own_covariance_m2) || !positive_definite(b.team_covariance_m2)) {
    throw std::invalid_argument("amcl: a ball sighting whose covariance is not positive definite");
  }
}

double ball_squared_mahalanobis(const field::FieldPose& pose, const BallSighting& b) {
  const double c = std::cos(pose.theta_rad), s = std::sin(pose.theta_rad);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  const Eigen::Vector2d e = pose.to_field(b.own_robot_m) - b.team_field_m;
  const Eigen::Matrix2d covariance = r * b.own_covariance_m2 * r.transpose() + b.team_covariance_m2;
  return e.dot(covariance.ldlt().solve(e));
}

}  // namespace naoloop::amcl
