#include "self_localization/localization_wire.h"

#include <Eigen/LU>
#include <cmath>

namespace naoloop::self_localization {

namespace {

std::optional<field::FeatureType> landmark_type(msg::FieldFeatureType t) {
  switch (t) {
    case msg::FEATURE_LINE:
      return field::FeatureType::kLine;
    case msg::FEATURE_L_CORNER:
      return field::FeatureType::kLCorner;
    case msg::FEATURE_T_JUNCTION:
      return field::FeatureType::kTJunction;
    case msg::FEATURE_X_CROSS:
      return field::FeatureType::kXCross;
    case msg::FEATURE_CENTRE_CIRCLE:
      return field::FeatureType::kCentreCircle;
    case msg::FEATURE_PENALTY_MARK:
      return field::FeatureType::kPenaltyMark;
    case msg::FEATURE_GOAL_POST:
      return field::FeatureType::kGoalPost;
    case msg::FEATURE_BALL:
      return std::nullopt;
  }
  return std::nullopt;
}

bool is_covariance(const Eigen::Matrix2d& c) {
  if (!c.allFinite()) return false;
  if (std::abs(c(0, 1) - c(1, 0)) > 1e-9 * (1 + std::abs(c(0, 1)))) return false;
  return c(0, 0) > 0 && c.determinant() > 0;
}

}  // namespace

std::optional<std::vector<percepts::Percept>> percepts_from_wire(const msg::FieldFeatures& m,
                                                                 std::string* why) {
  std::vector<percepts::Percept> out;
  for (std::size_t k = 0; k < m.features().size(); ++k) {
    const msg::FieldFeature& f = m.features()[k];
    const std::string which = "feature " + std::to_string(k);
    if (f.type() > msg::FEATURE_BALL) {
      *why = which + ": type out of range";
      return std::nullopt;
    }
    const auto type = landmark_type(f.type());
    if (!type) continue;
    percepts::Percept p;
    p.type = *type;
    p.position_m = {f.x_m(), f.y_m()};
    const auto& c = f.covariance_m2();
    p.covariance_m2 << c[0], c[1], c[2], c[3];
    const auto& own = f.own_covariance_m2();
    p.independent_covariance_m2 << own[0], own[1], own[2], own[3];
    for (int r = 0; r < 2; ++r) {
      for (int c = 0; c < percepts::kSharedAngles; ++c)
        p.shared_jacobian(r, c) =
            f.shared_jacobian()[static_cast<std::size_t>(r * percepts::kSharedAngles + c)];
    }
    if (!p.independent_covariance_m2.allFinite() || !p.shared_jacobian.allFinite()) {
      *why = which + ": own covariance or shared Jacobian not finite";
      return std::nullopt;
    }
    p.orientation_rad = f.orientation_rad();
    p.orientation_stddev_rad = f.orientation_stddev_rad();
    if (!p.position_m.allFinite() || !std::isfinite(p.orientation_rad)) {
      *why = which + ": position or orientation not finite";
      return std::nullopt;
    }
    if (!p.covariance_m2.allFinite()) {
      *why = which + ": covariance not finite";
      return std::nullopt;
    }
    if (!is_covariance(p.covariance_m2)) {
      *why = which + ": covariance not symmetric positive definite";
      return std::nullopt;
    }
    if (!std::isfinite(p.orientation_stddev_rad) || p.orientation_stddev_rad < 0) {
      *why = which + ": orientation deviation not a finite number >= 0";
      return std::nullopt;
    }
    out.push_back(p);
  }
  return out;
}

std::optional<std::vector<ball_filter::BallSighting>> balls_from_wire(const msg::FieldFeatures& m,
                                                                      std::string* why) {
  std::vector<ball_filter::BallSighting> out;
  for (std::size_t k = 0; k < m.features().size(); ++k) {
    const msg::FieldFeature& f = m.features()[k];
    if (f.type() != msg::FEATURE_BALL) continue;
    ball_filter::BallSighting b;
    b.robot_m = {f.x_m(), f.y_m()};
    const auto& c = f.covariance_m2();
    b.covariance_m2 << c[0], c[1], c[2], c[3];
    if (!b.robot_m.allFinite() || !is_covariance(b.covariance_m2)) {
      *why = "feature " + std::to_string(k) +
             " (ball): position or covariance not finite, or the covariance "
             "not symmetric positive definite";
      return std::nullopt;
    }
    out.push_back(b);
  }
  return out;
}

std::optional<amcl::FrameAngleVariances> angle_variances_from_wire(const msg::FieldFeatures& m,
                                                                   std::string* why) {
  amcl::FrameAngleVariances v;
  for (int k = 0; k < percepts::kSharedAngles; ++k) {
    v.persistent_rad2[k] = m.persistent_variance_rad2()[static_cast<std::size_t>(k)];
    v.white_rad2[k] = m.white_variance_rad2()[static_cast<std::size_t>(k)];
    if (!std::isfinite(v.persistent_rad2[k]) || v.persistent_rad2[k] < 0 || !std::isfinite(v.white_rad2[k]) ||
        v.white_rad2[k] < 0) {
      *why = "shared angle " + std::to_string(k) + ": variance not a finite number >= 0";
      return std::nullopt;
    }
  }
  return v;
}

self_locator::GameView game_view_from_wire(const msg::GameControl& m, int player) {
  using self_locator::GamePhase;
  self_locator::GameView v;
  switch (m.state()) {
    case msg::TEAM_GAME_INITIAL:
      v.phase = GamePhase::kInitial;
      break;
    case msg::TEAM_GAME_READY:
      v.phase = GamePhase::kReady;
      break;
    case msg::TEAM_GAME_SET:
      v.phase = GamePhase::kSet;
      break;
    case msg::TEAM_GAME_PLAYING:
      v.phase = GamePhase::kPlaying;
      break;
    case msg::TEAM_GAME_FINISHED:
      v.phase = GamePhase::kFinished;
      break;
    case msg::TEAM_GAME_STANDBY:
      v.phase = GamePhase::kStandby;
      break;
  }
  v.penalised = player >= 1 && player < static_cast<int>(m.penalty_of_player().size()) &&
                m.penalty_of_player()[static_cast<std::size_t>(player)] != 0;
  return v;
}

std::optional<field::FieldPose> odometry_from_wire(const msg::Odometry& m) {
  if (!std::isfinite(m.x_m()) || !std::isfinite(m.y_m()) || !std::isfinite(m.theta_rad()))
    return std::nullopt;
  return field::FieldPose{m.x_m(), m.y_m(), field::wrap_angle_rad(m.theta_rad())};
}

msg::RobotPose robot_pose_to_wire(const std::string& robot_id, std::uint64_t stamp_ns,
                                  const self_locator::LocatorEstimate& e) {
  msg::RobotPose m;
  m.robot_id(robot_id);
  m.stamp_ns(stamp_ns);
  m.pose().x_m(e.pose.x_m);
  m.pose().y_m(e.pose.y_m);
  m.pose().theta_rad(e.pose.theta_rad);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m.covariance()[static_cast<std::size_t>(3 * r + c)] = e.covariance(r, c);
  }
  m.quality(e.quality);
  m.particle_count(static_cast<std::uint32_t>(e.particle_count));
  return m;
}

msg::BallEstimate ball_estimate_to_wire(const std::string& robot_id, std::uint64_t stamp_ns,
                                        const ball_filter::BallEstimate& e) {
  msg::BallEstimate m;
  m.robot_id(robot_id);
  m.stamp_ns(stamp_ns);
  m.known(e.known);
  m.x_m(e.position_m.x());
  m.y_m(e.position_m.y());
  m.vx_mps(e.velocity_mps.x());
  m.vy_mps(e.velocity_mps.y());
  m.covariance_m2({e.position_covariance_m2(0, 0), e.position_covariance_m2(0, 1),
                   e.position_covariance_m2(1, 0), e.position_covariance_m2(1, 1)});
  m.age_s(e.age_s);
  m.sightings(static_cast<std::uint32_t>(e.sightings));
  return m;
}

}  // namespace naoloop::self_localization
