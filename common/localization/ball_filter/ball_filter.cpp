#include "localization/ball_filter/ball_filter.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace naoloop::ball_filter {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("ball filter: " + what);
}

bool positive_definite(const Eigen::Matrix2d& m) {
  if (!m.allFinite() || std::abs(m(0, 1) - m(1, 0)) > 1e-9 * (1.0 + std::abs(m(0, 1)))) return false;
  return m.llt().info() == Eigen::Success;
}

// A sighting in the field frame: z = (x, y) + R(theta) r, Z = R S R^T + J P J^T.
struct FieldSighting {
  Eigen::Vector2d z;
  Eigen::Matrix2d Z;
};

FieldSighting in_field(const BallSighting& b, const PoseWithCovariance& p) {
  const double c = std::cos(p.pose.theta_rad), s = std::sin(p.pose.theta_rad);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  Eigen::Matrix<double, 2, 3> J;
  J << 1.0, 0.0, -s * b.robot_m.x() - c * b.robot_m.y(),  //
      0.0, 1.0, c * b.robot_m.x() - s * b.robot_m.y();
  FieldSighting f;
  f.z = p.pose.to_field(b.robot_m);
  f.Z = R * b.covariance_m2 * R.transpose() + J * p.covariance * J.transpose();
  f.Z = 0.5 * (f.Z + f.Z.transpose());
  return f;
}

}  // namespace

void check(const BallFilterParameters& p) {
  require(std::isfinite(p.rolling_deceleration_mps2) && p.rolling_deceleration_mps2 >= 0.0,
          "rolling_deceleration_mps2 must be a finite number >= 0");
  require(std::isfinite(p.accel_noise_mps2) && p.accel_noise_mps2 > 0.0, "accel_noise_mps2 must be > 0");
  require(std::isfinite(p.initial_speed_stddev_mps) && p.initial_speed_stddev_mps > 0.0,
          "initial_speed_stddev_mps must be > 0");
  require(std::isfinite(p.gate) && p.gate > 0.0, "gate must be > 0");
  require(p.restart_after >= 1, "restart_after must be >= 1");
  require(std::isfinite(p.lost_after_s) && p.lost_after_s > 0.0, "lost_after_s must be > 0");
}

BallFilter::BallFilter(BallFilterParameters parameters) : parameters_(parameters) { check(parameters_); }

BallFilter::Track BallFilter::predicted(double time_s) const {
  const double dt = std::max(0.0, time_s - time_s_);
  Track t = track_;
  if (dt == 0.0) return t;
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F.block<2, 2>(0, 2) = dt * Eigen::Matrix2d::Identity();
  const double q = parameters_.accel_noise_mps2 * parameters_.accel_noise_mps2;
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  Q.block<2, 2>(0, 0) = q * dt * dt * dt / 3.0 * Eigen::Matrix2d::Identity();
  Q.block<2, 2>(0, 2) = Q.block<2, 2>(2, 0) = q * dt * dt / 2.0 * Eigen::Matrix2d::Identity();
  Q.block<2, 2>(2, 2) = q * dt * Eigen::Matrix2d::Identity();
  t.covariance = F * track_.covariance * F.transpose() + Q;

  // Constant deceleration along the velocity until the ball stops.
  const Eigen::Vector2d v = track_.state.tail<2>();
  const double speed = v.norm();
  const double a = parameters_.rolling_deceleration_mps2;
  if (speed == 0.0) return t;
  const double rolling_s = a > 0.0 ? std::min(dt, speed / a) : dt;
  const Eigen::Vector2d direction = v / speed;
  t.state.head<2>() =
      track_.state.head<2>() + direction * (speed * rolling_s - 0.5 * a * rolling_s * rolling_s);
  t.state.tail<2>() = direction * std::max(0.0, speed - a * rolling_s);
  return t;
}

void BallFilter::start(const Eigen::Vector2d& z, const Eigen::Matrix2d& Z, double time_s) {
  tracking_ = true;
  track_.state << z, 0.0, 0.0;
  track_.covariance.setZero();
  track_.covariance.block<2, 2>(0, 0) = Z;
  const double v = parameters_.initial_speed_stddev_mps;
  track_.covariance.block<2, 2>(2, 2) = v * v * Eigen::Matrix2d::Identity();
  time_s_ = time_s;
  last_fused_s_ = time_s;
  sightings_ = 1;
  ungated_in_a_row_ = 0;
}

FrameOutcome BallFilter::add_frame(double time_s, const std::vector<BallSighting>& balls,
                                   const PoseWithCovariance& pose) {
  require(std::isfinite(time_s), "the frame's time is not finite");
  require(std::isfinite(pose.pose.x_m) && std::isfinite(pose.pose.y_m) && std::isfinite(pose.pose.theta_rad),
          "the pose is not finite");
  require(pose.covariance.allFinite(), "the pose covariance is not finite");
  std::vector<FieldSighting> sightings;
  for (std::size_t k = 0; k < balls.size(); ++k) {
    require(balls[k].robot_m.allFinite(), "ball " + std::to_string(k) + ": position not finite");
    require(positive_definite(balls[k].covariance_m2),
            "ball " + std::to_string(k) + ": covariance not symmetric positive definite");
    sightings.push_back(in_field(balls[k], pose));
    require(positive_definite(sightings.back().Z),
            "ball " + std::to_string(k) + ": field covariance not positive definite (pose covariance?)");
  }
  if (sightings.empty()) return FrameOutcome::kNoBall;
  const double t = tracking_ ? std::max(time_s, time_s_) : time_s;

  if (!tracking_ || t - last_fused_s_ > parameters_.lost_after_s) {
    const auto most_certain =
        std::min_element(sightings.begin(), sightings.end(),
                         [](const auto& a, const auto& b) { return a.Z.trace() < b.Z.trace(); });
    start(most_certain->z, most_certain->Z, t);
    return FrameOutcome::kStarted;
  }

  const Track prior = predicted(t);
  double best_d2 = std::numeric_limits<double>::infinity();
  const FieldSighting* best = nullptr;
  Eigen::Matrix2d best_S;
  for (const FieldSighting& f : sightings) {
    const Eigen::Matrix2d S = prior.covariance.block<2, 2>(0, 0) + f.Z;
    const Eigen::Vector2d y = f.z - prior.state.head<2>();
    const double d2 = y.dot(S.llt().solve(y));
    if (d2 < best_d2) {
      best_d2 = d2;
      best = &f;
      best_S = S;
    }
  }
  if (best_d2 > parameters_.gate * parameters_.gate) {
    if (++ungated_in_a_row_ < parameters_.restart_after) return FrameOutcome::kGated;
    start(best->z, best->Z, t);
    return FrameOutcome::kRestarted;
  }
  Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
  H.block<2, 2>(0, 0) = Eigen::Matrix2d::Identity();
  const Eigen::Matrix<double, 4, 2> K = prior.covariance * H.transpose() * best_S.inverse();
  const Eigen::Matrix4d I_KH = Eigen::Matrix4d::Identity() - K * H;
  track_.state = prior.state + K * (best->z - prior.state.head<2>());
  track_.covariance = I_KH * prior.covariance * I_KH.transpose() + K * best->Z * K.transpose();
  track_.covariance = 0.5 * (track_.covariance + track_.covariance.transpose());
  time_s_ = t;
  last_fused_s_ = t;
  ++sightings_;
  ungated_in_a_row_ = 0;
  return FrameOutcome::kFused;
}

BallEstimate BallFilter::estimate(double time_s) const {
  BallEstimate e;
  if (!tracking_) return e;
  const double t = std::isfinite(time_s) ? std::max(time_s, time_s_) : time_s_;
  const Track now = predicted(t);
  e.age_s = t - last_fused_s_;
  e.known = e.age_s <= parameters_.lost_after_s;
  e.position_m = now.state.head<2>();
  e.velocity_mps = now.state.tail<2>();
  e.position_covariance_m2 = now.covariance.block<2, 2>(0, 0);
  e.sightings = sightings_;
  return e;
}

}  // namespace naoloop::ball_filter
