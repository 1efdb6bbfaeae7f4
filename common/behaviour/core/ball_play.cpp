#include "behaviour/core/ball_play.h"

#include <algorithm>
#include <cmath>

#include "behaviour/core/walk_to_pose.h"

namespace naoloop::behaviour {
namespace {

struct AimFrame {
  double ux = 1.0, uy = 0.0;  // along the aim line, from the ball to the aim
  double heading_rad = 0.0;   // atan2(u)
};

AimFrame aim_frame(const TeamBall& ball, double aim_x_m, double aim_y_m) {
  AimFrame f;
  const double dx = aim_x_m - ball.x_m;
  const double dy = aim_y_m - ball.y_m;
  const double n = std::hypot(dx, dy);
  if (n > 1e-9) {
    f.ux = dx / n;
    f.uy = dy / n;
  }
  f.heading_rad = std::atan2(f.uy, f.ux);
  return f;
}

// Through the ball: dribble, or line a foot up and kick.
BehaviourOutput walk_through(const PoseEstimate& own, const TeamBall& ball, const AimFrame& aim,
                             const BehaviourParameters& p) {
  const BallParameters& b = p.ball;
  const RobotPoint at = to_robot_frame(own.pose, ball.x_m, ball.y_m);
  const double turn_rad_s = p.go_to.turn_gain_per_s * wrap_angle_rad(aim.heading_rad - own.pose.theta_rad);
  BehaviourOutput out;
  out.command.motion = Motion::kWalk;
  out.command.turn_rad_s = turn_rad_s;
  if (!b.kick) {
    out.action = Action::kDribble;
    out.command.forward_mps = b.dribble_mps;
    out.command.left_mps = b.dribble_lateral_gain_per_s * at.y_m;
    out.command = clamp_to_limits(out.command, p.limits);
    return out;
  }
  const double side = at.y_m >= 0.0 ? 1.0 : -1.0;  // the foot on the ball's side
  const double lateral_error_m = at.y_m - side * b.foot_offset_m;
  if (at.x_m <= b.kick_reach_m && std::abs(lateral_error_m) <= b.kick_lateral_tolerance_m) {
    out.action = Action::kKick;
    out.command = WalkCommand{};
    out.command.motion = Motion::kKick;
    out.command.kick_foot = side > 0 ? KickFoot::kLeft : KickFoot::kRight;
    return out;
  }
  out.action = Action::kDribble;  // closing in on the ball with a foot in line
  out.command.forward_mps = at.x_m > b.kick_reach_m ? b.dribble_mps : 0.0;
  out.command.left_mps = b.dribble_lateral_gain_per_s * lateral_error_m;
  out.command = clamp_to_limits(out.command, p.limits);
  return out;
}

}  // namespace

team::Pose2 behind_ball_pose(const TeamBall& ball, double aim_x_m, double aim_y_m, double behind_m) {
  const AimFrame f = aim_frame(ball, aim_x_m, aim_y_m);
  return {ball.x_m - behind_m * f.ux, ball.y_m - behind_m * f.uy, f.heading_rad};
}

BehaviourOutput play_ball(const PoseEstimate& own, const TeamBall& ball, double aim_x_m, double aim_y_m,
                          const BehaviourParameters& p) {
  const BallParameters& b = p.ball;
  const AimFrame f = aim_frame(ball, aim_x_m, aim_y_m);
  const double rx = own.pose.x_m - ball.x_m;
  const double ry = own.pose.y_m - ball.y_m;
  const double s_m = rx * f.ux + ry * f.uy;
  const double l_m = -rx * f.uy + ry * f.ux;
  const double heading_error_rad = wrap_angle_rad(f.heading_rad - own.pose.theta_rad);
  if (s_m <= -b.behind_margin_m && std::abs(l_m) <= b.through_lateral_m &&
      std::abs(heading_error_rad) <= b.through_heading_rad) {
    return walk_through(own, ball, f, p);
  }
  team::Pose2 waypoint = behind_ball_pose(ball, aim_x_m, aim_y_m, b.behind_ball_m);
  Action action = Action::kGoBehindBall;
  if (s_m > -b.behind_margin_m && std::abs(l_m) < 0.9 * b.detour_m) {
    const double side = l_m >= 0.0 ? 1.0 : -1.0;
    waypoint = {ball.x_m - side * b.detour_m * f.uy - b.behind_ball_m * f.ux,
                ball.y_m + side * b.detour_m * f.ux - b.behind_ball_m * f.uy, f.heading_rad};
    action = Action::kGoAroundBall;
  }
  GoToResult r = walk_to_pose(own, waypoint, false, p.go_to, p.limits);
  if (r.at_target) {  // at the waypoint but not yet lined up to walk through: keep aligning
    GoToParameters strict = p.go_to;
    strict.arrive_m = 0.0;
    strict.std_tolerance_factor = 0.0;
    r = walk_to_pose(own, waypoint, false, strict, p.limits);
  }
  r.output.action = action;
  return r.output;
}

}  // namespace naoloop::behaviour
