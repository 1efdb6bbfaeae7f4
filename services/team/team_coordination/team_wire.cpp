#include "team/team_coordination/team_wire.h"

#include <cmath>

namespace naoloop::team_coordination {

msg::TeamRole role_to_wire(team::Role role) { return static_cast<msg::TeamRole>(static_cast<int>(role)); }

team::Role role_from_wire(msg::TeamRole role) { return role_from_index(static_cast<int>(role)); }

msg::TeamAssignmentMethod method_to_wire(team::AssignmentMethod method) {
  switch (method) {
    case team::AssignmentMethod::kAuction:
      return msg::TEAM_METHOD_AUCTION;
    case team::AssignmentMethod::kClaims:
      return msg::TEAM_METHOD_CLAIMS;
    case team::AssignmentMethod::kPostsRoles:
      break;
  }
  return msg::TEAM_METHOD_POSTS_ROLES;
}

team::Role role_from_index(int index) {
  if (index < 0 || index >= team::kNumRoles) return team::Role::kNone;
  return static_cast<team::Role>(index);
}

msg::TeamPerception perception_to_wire(const team::TeammateState& s, const std::string& robot_id,
                                       std::uint32_t cycle, double time_s) {
  msg::TeamPerception p;
  p.robot_id(robot_id);
  p.cycle(cycle);
  p.time_s(time_s);
  p.pose().x_m(s.pose.x_m);
  p.pose().y_m(s.pose.y_m);
  p.pose().theta_rad(s.pose.theta_rad);
  p.pose_std_m(s.pose_std_m);
  p.ball_seen(s.ball_seen);
  p.ball_x_m(s.ball_x_m);
  p.ball_y_m(s.ball_y_m);
  p.ball_age_s(s.ball_age_s);
  p.fallen(s.fallen);
  return p;
}

team::TeammateState perception_from_wire(const msg::TeamPerception& p, int player) {
  team::TeammateState s;
  s.player = player;
  s.pose = team::Pose2{p.pose().x_m(), p.pose().y_m(), p.pose().theta_rad()};
  s.pose_std_m = p.pose_std_m();
  s.ball_seen = p.ball_seen();
  s.ball_x_m = p.ball_x_m();
  s.ball_y_m = p.ball_y_m();
  s.ball_age_s = p.ball_age_s();
  s.fallen = p.fallen();
  return s;
}

std::optional<LocalizedPose> localized_pose_from_wire(const msg::RobotPose& p) {
  const auto& c = p.covariance();  // row-major (x, y, theta)
  for (double v : c) {
    if (!std::isfinite(v)) return std::nullopt;
  }
  const double xx = c[0], xy = c[1], yx = c[3], yy = c[4], tt = c[8];
  if (!std::isfinite(p.pose().x_m()) || !std::isfinite(p.pose().y_m()) ||
      !std::isfinite(p.pose().theta_rad()))
    return std::nullopt;
  if (xx < 0.0 || yy < 0.0 || tt < 0.0 || xy * xy > xx * yy * (1.0 + 1e-9) ||
      std::abs(xy - yx) > 1e-9 * (xx + yy))
    return std::nullopt;
  // The larger eigenvalue of [[xx, xy], [xy, yy]].
  const double mean = 0.5 * (xx + yy);
  const double spread = std::sqrt(0.25 * (xx - yy) * (xx - yy) + xy * xy);
  LocalizedPose out;
  out.pose = team::Pose2{p.pose().x_m(), p.pose().y_m(), p.pose().theta_rad()};
  out.pose_std_m = std::sqrt(mean + spread);
  return out;
}

msg::TeamDecision decision_to_wire(const team::Assignment& a, const std::string& robot_id,
                                   std::uint32_t cycle, int player, team::AssignmentMethod method,
                                   int teammates_heard) {
  msg::TeamDecision d;
  d.robot_id(robot_id);
  d.cycle(cycle);
  d.player(static_cast<std::uint8_t>(player));
  d.method(method_to_wire(method));
  for (int p = 0; p < 6; ++p) {
    d.role_of_player()[p] = role_to_wire(a.role_of_player[p]);
    d.target_of_player()[p].x_m(a.target_of_player[p].x_m);
    d.target_of_player()[p].y_m(a.target_of_player[p].y_m);
    d.target_of_player()[p].theta_rad(a.target_of_player[p].theta_rad);
    d.task_of_player()[p] = static_cast<std::int16_t>(a.task_of_player[p]);
  }
  d.hash(a.hash());
  d.teammates_heard(static_cast<std::uint8_t>(teammates_heard));
  return d;
}

team::Assignment decision_from_wire(const msg::TeamDecision& d) {
  team::Assignment a;
  for (int p = 0; p < 6; ++p) {
    a.role_of_player[p] = role_from_wire(d.role_of_player()[p]);
    const auto& t = d.target_of_player()[p];
    a.target_of_player[p] = team::Pose2{t.x_m(), t.y_m(), t.theta_rad()};
    a.task_of_player[p] = d.task_of_player()[p];
  }
  return a;
}

team::GameState game_state_from_gc(spl::GcState state) {
  switch (state) {
    case spl::GcState::kReady:
      return team::GameState::kReady;
    case spl::GcState::kSet:
      return team::GameState::kSet;
    case spl::GcState::kPlaying:
      return team::GameState::kPlaying;
    case spl::GcState::kFinished:
      return team::GameState::kFinished;
    case spl::GcState::kInitial:
    case spl::GcState::kStandby:
      break;
  }
  return team::GameState::kInitial;
}

msg::TeamGameState game_state_to_wire(spl::GcState state) {
  return static_cast<msg::TeamGameState>(static_cast<int>(state));
}

bool ball_estimate_usable(const msg::BallEstimate& ball) {
  return std::isfinite(ball.x_m()) && std::isfinite(ball.y_m()) && std::isfinite(ball.age_s()) &&
         ball.age_s() >= 0.0;
}

msg::BallEstimate team_ball_to_wire(const std::optional<team_robot::TeammateBall>& ball,
                                    const std::string& robot_id, std::uint64_t stamp_ns) {
  msg::BallEstimate m;
  m.robot_id(robot_id);
  m.stamp_ns(stamp_ns);
  m.age_s(1e9);
  m.covariance_m2({1.0, 0.0, 0.0, 1.0});
  if (!ball) return m;
  m.known(ball->age_s <= kTeamBallKnownFor_s);
  m.x_m(ball->x_m);
  m.y_m(ball->y_m);
  m.age_s(ball->age_s);
  const double stddev_m = kTeamBallStddev_m + kTeamBallDrift_mps * ball->age_s;
  m.covariance_m2({stddev_m * stddev_m, 0.0, 0.0, stddev_m * stddev_m});
  return m;
}

}  // namespace naoloop::team_coordination
