#include "localization/amcl/shared_angle_estimator.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>

namespace naoloop::amcl {

namespace {

using percepts::kSharedAngles;
using percepts::SharedAngles;
using percepts::SharedJacobian;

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
  const Matrix8 angles = covariance_ + Matrix8(noise_angles_rad2().asDiagonal());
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

namespace {

// The residual rows of one percept at `pose` against the nearest field feature of its type (a line
// point: one row, across the line; a point: two), its position first corrected by `mean`.
std::vector<ResidualRow> percept_rows(const percepts::Percept& p, const SharedAngles& mean,
                                      const field::FieldPose& pose, const AssociationGrid& grid) {
  const Eigen::Vector2d f = pose.to_field(p.position_m - p.shared_jacobian * mean);
  std::vector<ResidualRow> rows;
  if (p.type == field::FeatureType::kLine) {
    const Eigen::Vector2d q_f = grid.nearest_line_point(f);
    const Eigen::Vector2d e_f = f - q_f;
    if (e_f.norm() < 1e-6) return rows;  // on the line: its normal is not known
    const double c = std::cos(pose.theta_rad), s = std::sin(pose.theta_rad);
    const Eigen::Vector2d n_f = e_f.normalized();
    const Eigen::Vector2d n_r(c * n_f.x() + s * n_f.y(), -s * n_f.x() + c * n_f.y());
    ResidualRow r;
    r.y = n_r.dot(p.position_m - pose.to_robot(q_f));
    r.g = n_r.transpose() * p.shared_jacobian;
    r.q = -n_r.transpose() * robot_point_jacobian(pose, q_f);
    r.own_direction = n_r;
    rows.push_back(r);
    return rows;
  }
  const Eigen::Vector2d q_f = grid.nearest_point(p.type, f).position_m;
  const Eigen::Vector2d y = p.position_m - pose.to_robot(q_f);
  const Eigen::Matrix<double, 2, 3> jq = -robot_point_jacobian(pose, q_f);
  for (int axis = 0; axis < 2; ++axis) {
    ResidualRow r;
    r.y = y[axis];
    r.g = p.shared_jacobian.row(axis);
    r.q = jq.row(axis);
    r.own_direction = Eigen::Vector2d::Unit(axis);
    rows.push_back(r);
  }
  return rows;
}

// The covariance of the rows' residuals but for the learned angles' part: the frame's white and
// unlearned angles, the pose, and each percept's own noise (rows of one percept only).
Eigen::MatrixXd residual_noise(const std::vector<ResidualRow>& rows,
                               const std::vector<percepts::Percept>& percepts,
                               const SharedAngles& noise_angles, const Eigen::Matrix3d& pose_covariance) {
  const int m = static_cast<int>(rows.size());
  Eigen::MatrixXd r(m, m);
  for (int a = 0; a < m; ++a) {
    for (int b = 0; b < m; ++b) {
      double own = 0.0;
      if (rows[a].percept == rows[b].percept) {
        const auto& p = percepts[static_cast<std::size_t>(rows[a].percept)];
        own = rows[a].own_direction.dot(p.independent_covariance_m2 * rows[b].own_direction);
      }
      r(a, b) = (rows[a].g * noise_angles.asDiagonal() * rows[b].g.transpose()).value() +
                (rows[a].q * pose_covariance * rows[b].q.transpose()).value() + own;
    }
  }
  return r;
}

Eigen::MatrixXd jacobian_of(const std::vector<ResidualRow>& rows) {
  Eigen::MatrixXd h(static_cast<int>(rows.size()), kSharedAngles);
  for (std::size_t a = 0; a < rows.size(); ++a) h.row(static_cast<int>(a)) = rows[a].g;
  return h;
}

Eigen::VectorXd innovation_of(const std::vector<ResidualRow>& rows, const SharedAngles& mean) {
  Eigen::VectorXd nu(static_cast<int>(rows.size()));
  for (std::size_t a = 0; a < rows.size(); ++a) nu[static_cast<int>(a)] = rows[a].y - rows[a].g.dot(mean);
  return nu;
}

}  // namespace

SharedAngles SharedAngleEstimator::noise_angles_rad2() const {
  SharedAngles v = prior_.white_rad2;
  for (int k = 0; k < kSharedAngles; ++k) {
    if (!parameters_.learned[static_cast<std::size_t>(k)]) v[k] += prior_.persistent_rad2[k];
  }
  return v;
}

std::vector<ResidualRow> SharedAngleEstimator::gated_rows(const std::vector<percepts::Percept>& percepts,
                                                          const field::FieldPose& pose,
                                                          const Eigen::Matrix3d& pose_covariance,
                                                          const AssociationGrid& grid, int* used) const {
  const SharedAngles noise = noise_angles_rad2();
  const double gate2 = parameters_.gate_sigma * parameters_.gate_sigma;
  std::vector<ResidualRow> rows;
  *used = 0;
  for (std::size_t i = 0; i < percepts.size(); ++i) {
    if (!has_jacobian(percepts[i])) continue;
    std::vector<ResidualRow> mine = percept_rows(percepts[i], mean_, pose, grid);
    if (mine.empty()) continue;
    for (ResidualRow& r : mine) r.percept = static_cast<int>(i);
    const Eigen::MatrixXd h = jacobian_of(mine);
    const Eigen::MatrixXd s =
        h * covariance_ * h.transpose() + residual_noise(mine, percepts, noise, pose_covariance);
    const Eigen::VectorXd nu = innovation_of(mine, mean_);
    if (nu.dot(s.ldlt().solve(nu)) > gate2 * static_cast<double>(mine.size())) continue;
    rows.insert(rows.end(), mine.begin(), mine.end());
    ++*used;
  }
  return rows;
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
  int used = 0;
  const std::vector<ResidualRow> rows = gated_rows(percepts, pose, pose_covariance, grid, &used);
  if (used < parameters_.min_percepts) return 0;
  // The frame's update: every residual together (the white angles and the pose are shared).
  const int m = static_cast<int>(rows.size());
  const Eigen::MatrixXd h = jacobian_of(rows);
  const Eigen::MatrixXd r = residual_noise(rows, percepts, noise_angles_rad2(), pose_covariance);
  const Eigen::MatrixXd s = h * covariance_ * h.transpose() + r;
  const Eigen::MatrixXd k = covariance_ * h.transpose() * s.ldlt().solve(Eigen::MatrixXd::Identity(m, m));
  mean_ += k * innovation_of(rows, mean_);
  const Matrix8 i_kh = Matrix8::Identity() - k * h;
  covariance_ = i_kh * covariance_ * i_kh.transpose() + k * r * k.transpose();
  covariance_ = 0.5 * (covariance_ + covariance_.transpose());
  return used;
}

}  // namespace naoloop::amcl
