#include "behaviour/core/walk_to_pose.h"

#include <algorithm>
#include <cmath>

namespace naoloop::behaviour {
namespace {

constexpr double kPi = 3.14159265358979323846;

WalkCommand walk(double forward_mps, double left_mps, double turn_rad_s) {
  WalkCommand c;
  c.motion = Motion::kWalk;
  c.forward_mps = forward_mps;
  c.left_mps = left_mps;
  c.turn_rad_s = turn_rad_s;
  return c;
}

bool within_tolerance(double distance_m, double heading_error_rad, double tolerance_m, bool was_at_target,
                      const GoToParameters& p) {
  if (was_at_target)
    return distance_m <= std::max(p.leave_m, tolerance_m) &&
           std::abs(heading_error_rad) <= 2.0 * p.heading_tolerance_rad;
  return distance_m < tolerance_m && std::abs(heading_error_rad) < p.heading_tolerance_rad;
}

}  // namespace

double wrap_angle_rad(double angle_rad) {
  double a = std::fmod(angle_rad + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

RobotPoint to_robot_frame(const team::Pose2& robot, double x_m, double y_m) {
  const double dx = x_m - robot.x_m;
  const double dy = y_m - robot.y_m;
  const double c = std::cos(robot.theta_rad);
  const double s = std::sin(robot.theta_rad);
  return {c * dx + s * dy, -s * dx + c * dy};
}

WalkCommand clamp_to_limits(WalkCommand command, const WalkLimits& limits) {
  command.forward_mps = std::clamp(command.forward_mps, -limits.max_backward_mps, limits.max_forward_mps);
  command.left_mps = std::clamp(command.left_mps, -limits.max_left_mps, limits.max_left_mps);
  command.turn_rad_s = std::clamp(command.turn_rad_s, -limits.max_turn_rad_s, limits.max_turn_rad_s);
  return command;
}

GoToResult walk_to_pose(const PoseEstimate& own, const team::Pose2& target, bool was_at_target,
                        const GoToParameters& p, const WalkLimits& limits) {
  const RobotPoint t = to_robot_frame(own.pose, target.x_m, target.y_m);
  const double distance_m = std::hypot(t.x_m, t.y_m);
  const double heading_error_rad = wrap_angle_rad(target.theta_rad - own.pose.theta_rad);
  const double tolerance_m = std::max(p.arrive_m, p.std_tolerance_factor * own.position_std_m);
  GoToResult r;
  if (within_tolerance(distance_m, heading_error_rad, tolerance_m, was_at_target, p)) {
    r.output.action = Action::kAtPost;
    r.at_target = true;
    return r;
  }
  if (distance_m < p.align_distance_m) {
    r.output.action = Action::kAlign;
    r.output.command = walk(p.position_gain_per_s * t.x_m, p.position_gain_per_s * t.y_m,
                            p.turn_gain_per_s * heading_error_rad);
  } else {
    const double bearing_rad = std::atan2(t.y_m, t.x_m);
    const double forward_mps =
        std::abs(bearing_rad) < p.walk_bearing_rad ? limits.max_forward_mps * std::cos(bearing_rad) : 0.0;
    r.output.action = Action::kGoToPost;
    r.output.command = walk(forward_mps, 0.0, p.turn_gain_per_s * bearing_rad);
  }
  r.output.command = clamp_to_limits(r.output.command, limits);
  return r;
}

}  // namespace naoloop::behaviour
