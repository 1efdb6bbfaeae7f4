#include "motion/match_world/walking_opponents.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace naoloop::match_world {
namespace {

constexpr double kPi = 3.14159265358979323846;

double wrap_rad(double angle_rad) { return std::remainder(angle_rad, 2.0 * kPi); }

bool on_carpet(double x_m, double y_m) {
  return std::abs(x_m) <= 0.5 * kCarpetLengthM - kWalkerMarginM &&
         std::abs(y_m) <= 0.5 * kCarpetWidthM - kWalkerMarginM;
}

}  // namespace

bool in_own_goal_area(double x_m, double y_m) {
  return x_m >= 0.5 * kFieldLengthM - kGoalAreaLengthM && std::abs(y_m) <= 0.5 * kGoalAreaWidthM;
}

WalkingOpponents::WalkingOpponents(std::vector<FieldPose> start, const WalkerParameters& parameters)
    : start_(std::move(start)), poses_(start_), parameters_(parameters) {}

void WalkingOpponents::reset() { poses_ = start_; }

void WalkingOpponents::step(const Eigen::Vector2d& ball_m, double dt_s) {
  for (std::size_t k = 0; k < poses_.size(); ++k) step_one(k, ball_m, dt_s);
}

void WalkingOpponents::step_one(std::size_t k, const Eigen::Vector2d& ball_m, double dt_s) {
  FieldPose& p = poses_[k];
  const Eigen::Vector2d to_ball(ball_m.x() - p.x_m, ball_m.y() - p.y_m);
  const double distance_m = to_ball.norm();
  if (distance_m > 1e-9) {
    const double max_turn_rad = parameters_.turn_rad_s * dt_s;
    const double error_rad = wrap_rad(std::atan2(to_ball.y(), to_ball.x()) - p.heading_rad);
    p.heading_rad = wrap_rad(p.heading_rad + std::clamp(error_rad, -max_turn_rad, max_turn_rad));
  }
  const double left_rad = wrap_rad(std::atan2(to_ball.y(), to_ball.x()) - p.heading_rad);
  const double step_m = std::min(parameters_.speed_m_s * std::max(0.0, std::cos(left_rad)) * dt_s,
                                 distance_m - parameters_.stop_short_m);
  if (step_m <= 0.0) return;
  const double x_m = p.x_m + step_m * std::cos(p.heading_rad);
  const double y_m = p.y_m + step_m * std::sin(p.heading_rad);
  if (!may_stand_at(k, p, x_m, y_m)) return;
  p.x_m = x_m;
  p.y_m = y_m;
}

bool WalkingOpponents::may_stand_at(std::size_t k, const FieldPose& from, double x_m, double y_m) const {
  // Into a place it may not walk from one it may: refused; a walker that starts there walks out.
  if (!on_carpet(x_m, y_m) && on_carpet(from.x_m, from.y_m)) return false;
  if (in_own_goal_area(x_m, y_m) && !in_own_goal_area(from.x_m, from.y_m)) return false;
  for (std::size_t j = 0; j < poses_.size(); ++j) {
    if (j != k && std::hypot(poses_[j].x_m - x_m, poses_[j].y_m - y_m) < kMinWalkerSpacingM) return false;
  }
  return true;
}

}  // namespace naoloop::match_world
