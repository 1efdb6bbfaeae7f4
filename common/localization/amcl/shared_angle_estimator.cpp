#include "localization/amcl/shared_angle_estimator.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>

namespace naoloop::amcl {

namespace {

using percepts::kSharedAngles;
using percepts::SharedAngles;
using percepts::SharedJacobian;
using RowJ = Eigen::Matrix<double, 1, kSharedAngles>;

// One scalar residual of a frame: y = g e + (pose error) q + own noise.
struct ResidualRow {
  double y = 0.0;
  RowJ g = RowJ::Zero();                                    // d(y)/d(shared angles)
  Eigen::RowVector3d q = Eigen::RowVector3d::Zero();        // d(y)/d(pose)
  int percept = 0;                                          // which percept (rows of one percept share noise)
  Eigen::Vector2d own_direction = Eigen::Vector2d::Zero();  // y's direction in the robot frame
};

// d(point in the robot frame)/d(pose) of a field point q_f seen from `pose`.
Eigen::Matrix<double, 2, 3> robot_point_jacobian(const field::FieldPose& pose, const Eigen::Vector2d& q_f) {
  const double c = std::cos(pose.theta_rad), s = std::sin(pose.theta_rad);
  const Eigen::Vector2d d = q_f - pose.position_m();
  Eigen::Matrix<double, 2, 3> j;
  j << -c, -s, -s * d.x() + c * d.y(),  //
      s, -c, -c * d.x() - s * d.y();
  return j;
}

bool has_jacobian(const percepts::Percept& p) { return !p.shared_jacobian.isZero(0.0); }

}  // namespace

SharedAngleEstimator::SharedAngleEstimator(const SharedAngleEstimatorParameters& parameters)
    : parameters_(parameters) {}

void SharedAngleEstimator::set_prior(const FrameAngleVariances& variances) {
  if (active_ && variances.persistent_rad2 == prior_.persistent_rad2 &&
      variances.white_rad2 == prior_.white_rad2)
    return;
  const bool same_persistent = active_ && variances.persistent_rad2 == prior_.persistent_rad2;
  prior_ = variances;
  if (same_persistent) return;  // only the white part changed: what was learned stays
  mean_.setZero();
  covariance_.setZero();
  active_ = false;
  for (int k = 0; k < kSharedAngles; ++k) {
    if (!parameters_.learned[static_cast<std::size_t>(k)]) continue;
    covariance_(k, k) = variances.persistent_rad2[k];
    if (variances.persistent_rad2[k] > 0.0) active_ = true;
  }
}

SharedAngles SharedAngleEstimator::stddev_rad() const { return covariance_.diagonal().cwiseSqrt(); }

std::vector<percepts::Percept> SharedAngleEstimator::corrected(
    const std::vector<percepts::Percept>& percepts) const {
  if (!active_) return percepts;
  SharedAngles unlearned = prior_.white_rad2;
  for (int k = 0; k < kSharedAngles; ++k) {
    if (!parameters_.learned[static_cast<std::size_t>(k)]) unlearned[k] += prior_.persistent_rad2[k];
  }
  const Matrix8 angles = covariance_ + Matrix8(unlearned.asDiagonal());
  std::vector<percepts::Percept> out = percepts;
  for (percepts::Percept& p : out) {
    if (!has_jacobian(p)) continue;
    p.position_m -= p.shared_jacobian * mean_;
    p.covariance_m2 =
        p.independent_covariance_m2 + p.shared_jacobian * angles * p.shared_jacobian.transpose();
    p.covariance_m2 = 0.5 * (p.covariance_m2 + p.covariance_m2.transpose());
  }
  return out;
}

int SharedAngleEstimator::learn(const std::vector<percepts::Percept>& percepts, const field::FieldPose& pose,
                                const Eigen::Matrix3d& pose_covariance, const AssociationGrid& grid) {
  if (!active_) return 0;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> spread(pose_covariance.topLeftCorner<2, 2>());
  if (std::sqrt(std::max(0.0, spread.eigenvalues().maxCoeff())) > parameters_.max_pose_stddev_m) return 0;
  for (int k = 0; k < kSharedAngles; ++k) {
    if (parameters_.learned[static_cast<std::size_t>(k)])
      covariance_(k, k) += parameters_.random_walk_rad_per_frame * parameters_.random_walk_rad_per_frame;
  }
  SharedAngles noise_angles = prior_.white_rad2;
  for (int k = 0; k < kSharedAngles; ++k) {
    if (!parameters_.learned[static_cast<std::size_t>(k)]) noise_angles[k] += prior_.persistent_rad2[k];
  }
  // The rows of every percept associated at this pose, gated one percept at a time.
  std::vector<ResidualRow> rows;
  const double gate2 = parameters_.gate_sigma * parameters_.gate_sigma;
  int used = 0;
  for (std::size_t i = 0; i < percepts.size(); ++i) {
    const percepts::Percept& p = percepts[i];
    if (!has_jacobian(p)) continue;
    const Eigen::Vector2d p_corrected = p.position_m - p.shared_jacobian * mean_;
    const Eigen::Vector2d f = pose.to_field(p_corrected);
    std::vector<ResidualRow> mine;
    if (p.type == field::FeatureType::kLine) {
      const Eigen::Vector2d q_f = grid.nearest_line_point(f);
      const Eigen::Vector2d e_f = f - q_f;
      if (e_f.norm() < 1e-6) continue;  // on the line: its normal is not known
      const double c = std::cos(pose.theta_rad), s = std::sin(pose.theta_rad);
      const Eigen::Vector2d n_f = e_f.normalized();
      const Eigen::Vector2d n_r(c * n_f.x() + s * n_f.y(), -s * n_f.x() + c * n_f.y());
      ResidualRow r;
      r.y = n_r.dot(p.position_m - pose.to_robot(q_f));
      r.g = n_r.transpose() * p.shared_jacobian;
      r.q = -n_r.transpose() * robot_point_jacobian(pose, q_f);
      r.own_direction = n_r;
      mine.push_back(r);
    } else {
      const Eigen::Vector2d q_f = grid.nearest_point(p.type, f).position_m;
      const Eigen::Vector2d y = p.position_m - pose.to_robot(q_f);
      const Eigen::Matrix<double, 2, 3> jq = -robot_point_jacobian(pose, q_f);
      for (int axis = 0; axis < 2; ++axis) {
        ResidualRow r;
        r.y = y[axis];
        r.g = p.shared_jacobian.row(axis);
        r.q = jq.row(axis);
        r.own_direction = Eigen::Vector2d::Unit(axis);
        mine.push_back(r);
      }
    }
    // Gate the percept on its own innovation.
    const int m = static_cast<int>(mine.size());
    Eigen::MatrixXd s(m, m);
    Eigen::VectorXd nu(m);
    for (int a = 0; a < m; ++a) {
      nu[a] = mine[a].y - mine[a].g.dot(mean_);
      for (int b = 0; b < m; ++b) {
        s(a, b) = (mine[a].g * covariance_ * mine[b].g.transpose()).value() +
                  (mine[a].g * noise_angles.asDiagonal() * mine[b].g.transpose()).value() +
                  (mine[a].q * pose_covariance * mine[b].q.transpose()).value() +
                  mine[a].own_direction.dot(p.independent_covariance_m2 * mine[b].own_direction);
      }
    }
    if (nu.dot(s.ldlt().solve(nu)) > gate2 * m) continue;
    for (ResidualRow& r : mine) {
      r.percept = static_cast<int>(i);
      rows.push_back(r);
    }
    ++used;
  }
  if (used < parameters_.min_percepts) return 0;
  // The frame's update: every residual together (the white angles and the pose are shared).
  const int m = static_cast<int>(rows.size());
  Eigen::MatrixXd h(m, kSharedAngles), r(m, m);
  Eigen::VectorXd nu(m);
  for (int a = 0; a < m; ++a) {
    h.row(a) = rows[a].g;
    nu[a] = rows[a].y - rows[a].g.dot(mean_);
    for (int b = 0; b < m; ++b) {
      double own = 0.0;
      if (rows[a].percept == rows[b].percept) {
        own = rows[a].own_direction.dot(
            percepts[static_cast<std::size_t>(rows[a].percept)].independent_covariance_m2 *
            rows[b].own_direction);
      }
      r(a, b) = (rows[a].g * noise_angles.asDiagonal() * rows[b].g.transpose()).value() +
                (rows[a].q * pose_covariance * rows[b].q.transpose()).value() + own;
    }
  }
  const Eigen::MatrixXd s = h * covariance_ * h.transpose() + r;
  const Eigen::MatrixXd k = covariance_ * h.transpose() * s.ldlt().solve(Eigen::MatrixXd::Identity(m, m));
  mean_ += k * nu;
  const Matrix8 i_kh = Matrix8::Identity() - k * h;
  covariance_ = i_kh * covariance_ * i_kh.transpose() + k * r * k.transpose();
  covariance_ = 0.5 * (covariance_ + covariance_.transpose());
  return used;
}

}  // namespace naoloop::amcl
