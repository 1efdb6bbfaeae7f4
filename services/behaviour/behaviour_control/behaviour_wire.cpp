#include "behaviour_control/behaviour_wire.h"

#include <cmath>

namespace naoloop::behaviour_control {
namespace {

using team::Role;

// idl/team.idl keeps common/team/core's Role order.
Role role_from_wire(msg::TeamRole role) {
  const int i = static_cast<int>(role);
  return i >= 0 && i < team::kNumRoles ? static_cast<Role>(i) : Role::kNone;
}

bool finite(const msg::FieldPose& p) {
  return std::isfinite(p.x_m()) && std::isfinite(p.y_m()) && std::isfinite(p.theta_rad());
}

team::Pose2 pose2(const msg::FieldPose& p) { return {p.x_m(), p.y_m(), p.theta_rad()}; }

team::GameState state_from_wire(msg::TeamGameState s) {
  switch (s) {
    case msg::TEAM_GAME_READY:
      return team::GameState::kReady;
    case msg::TEAM_GAME_SET:
      return team::GameState::kSet;
    case msg::TEAM_GAME_PLAYING:
      return team::GameState::kPlaying;
    case msg::TEAM_GAME_FINISHED:
      return team::GameState::kFinished;
    default:
      return team::GameState::kInitial;  // INITIAL, STANDBY
  }
}

}  // namespace

std::optional<behaviour::PoseEstimate> pose_from_wire(const msg::RobotPose& p, std::string* why) {
  const auto& c = p.covariance();  // row-major (x, y, theta)
  for (double v : c) {
    if (!std::isfinite(v)) {
      *why = "a covariance entry is not finite";
      return std::nullopt;
    }
  }
  if (!finite(p.pose())) {
    *why = "the pose is not finite";
    return std::nullopt;
  }
  const double xx = c[0], xy = c[1], yx = c[3], yy = c[4], tt = c[8];
  if (xx < 0.0 || yy < 0.0 || tt < 0.0 || xy * xy > xx * yy * (1.0 + 1e-9) ||
      std::abs(xy - yx) > 1e-9 * (xx + yy) + 1e-15) {
    *why = "the covariance is not a covariance";
    return std::nullopt;
  }
  const double mean = 0.5 * (xx + yy);
  const double spread = std::sqrt(0.25 * (xx - yy) * (xx - yy) + xy * xy);
  return behaviour::PoseEstimate{pose2(p.pose()), std::sqrt(mean + spread), std::sqrt(tt)};
}

std::optional<DecisionView> decision_from_wire(const msg::TeamDecision& d, bool playing, double behind_ball_m,
                                               std::string* why) {
  const int player = d.player();
  if (player < 1 || player > team::kMaxPlayers) {
    *why = "player " + std::to_string(player) + " is not 1..5";
    return std::nullopt;
  }
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    if (!finite(d.target_of_player()[p])) {
      *why = "the target of player " + std::to_string(p) + " is not finite";
      return std::nullopt;
    }
  }
  DecisionView v;
  v.player = player;
  v.order.role = role_from_wire(d.role_of_player()[player]);
  v.order.target = pose2(d.target_of_player()[player]);
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    const Role r = role_from_wire(d.role_of_player()[p]);
    const team::Pose2 t = pose2(d.target_of_player()[p]);
    if (r == Role::kPalang && p != player) {
      v.order.palang_assigned = true;
      v.order.palang_post = t;
    }
    if (r == Role::kLeader && playing) {
      v.ball.known = true;
      v.ball.x_m = t.x_m + behind_ball_m * std::cos(t.theta_rad);
      v.ball.y_m = t.y_m + behind_ball_m * std::sin(t.theta_rad);
      v.ball.age_s = 0.0;
    }
  }
  return v;
}

behaviour::GameView game_from_wire(const msg::GameControl& g, int player) {
  behaviour::GameView v;
  v.state = state_from_wire(g.state());
  v.our_kickoff = g.our_kickoff();
  v.penalised = player >= 1 && player <= 20 && g.penalty_of_player()[static_cast<std::size_t>(player)] != 0;
  return v;
}

msg::WalkRequest walk_request_to_wire(const behaviour::WalkCommand& c, const std::string& robot_id,
                                      std::uint32_t request_id, std::uint64_t stamp_ns) {
  msg::WalkRequest r;
  r.robot_id(robot_id);
  r.request_id(request_id);
  r.start_cycle(0);
  r.mode(c.motion == behaviour::Motion::kWalk   ? msg::MOTION_WALK
         : c.motion == behaviour::Motion::kKick ? msg::MOTION_KICK
                                                : msg::MOTION_STAND);
  r.forward_mps(c.motion == behaviour::Motion::kWalk ? c.forward_mps : 0.0);
  r.left_mps(c.motion == behaviour::Motion::kWalk ? c.left_mps : 0.0);
  r.turn_rad_s(c.motion == behaviour::Motion::kWalk ? c.turn_rad_s : 0.0);
  r.kick_foot(c.kick_foot == behaviour::KickFoot::kRight ? msg::KICK_RIGHT : msg::KICK_LEFT);
  r.stamp_ns(stamp_ns);
  return r;
}

}  // namespace naoloop::behaviour_control
