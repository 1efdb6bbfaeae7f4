#include "team/team_sim/team_world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace naoloop::team_sim {
namespace {

using team::GameState;
using team::Pose2;
using team::Role;

constexpr double kPi = 3.14159265358979323846;
constexpr double kRobotRadius_m = 0.15;
constexpr double kBallBehind_m = 0.15;      // where a kicker stands behind the ball
constexpr double kHeadingNoise_rad = 0.05;  // localisation heading error (standard deviation)
constexpr double kKickAngleNoise_rad = 0.12;
constexpr double kKickoffHold_s = 10.0;
constexpr double kReceiverReady_m = 1.5;  // the kick-off pass waits until Palang is this near its post
constexpr double kPassWait_s = 6.0;  //   or this long after the kick-off (before the defenders may come)  //
                                     //   the defending team waits this long (or until the ball moves)

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// Where robots stand when they come onto the field (INITIAL): along our right side line, facing in.
Pose2 entry_pose(int player, bool opponent) {
  const double x = -0.6 - 0.7 * (player - 1);
  return {opponent ? -x : x, -3.0, kPi / 2};
}

// The opponents' posts (mirrored: they attack -x). Index 1..5.
Pose2 opponent_post(int player, bool kicking, double ball_x_m, double ball_y_m) {
  switch (player) {
    case 1:
      return {4.2, std::clamp(0.25 * ball_y_m, -0.6, 0.6), kPi};
    case 2:
      return {std::clamp(3.0 + 0.2 * ball_x_m, 1.2, 3.6), -0.34 + 0.3 * ball_y_m, kPi};
    case 3:
      return {std::clamp(2.2 + 0.3 * ball_x_m, 0.5, 3.4), 0.64 + 0.3 * ball_y_m, kPi};
    case 4:
      return {std::clamp(1.2 + 0.4 * ball_x_m, -3.0, 3.0), 1.8, kPi};
    default:
      return {kicking ? 0.2 : 0.95, 0.0, kPi};
  }
}

}  // namespace

TeamWorld::TeamWorld(WorldConfig config)
    : config_(std::move(config)), gc_(config_.script), rng_(config_.seed) {
  if (!(config_.cycle_s > 0.0)) throw std::invalid_argument("TeamWorld: cycle_s must be positive");
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    truth_.ours[static_cast<std::size_t>(p)].pose = entry_pose(p, false);
    truth_.opponents[static_cast<std::size_t>(p)].pose = entry_pose(p, true);
  }
  for (double& s : ball_last_seen_s_) s = -1e9;
  update_perception();
}

bool TeamWorld::kicked_since_playing() const {
  return truth_.last_kick_s >= 0.0 && truth_.last_kick_s >= time_s() - gc_.info().secs_since_playing - 1e-9;
}

bool TeamWorld::kickoff_over() const {
  return gc_.info().secs_since_playing >= kKickoffHold_s || kicked_since_playing();
}

void TeamWorld::move_robot(RobotTruth& robot, const Pose2& target, double speed_scale) {
  const double dt = config_.cycle_s;
  const double dx = target.x_m - robot.pose.x_m;
  const double dy = target.y_m - robot.pose.y_m;
  const double d = std::hypot(dx, dy);
  const double heading_goal = d > 0.5 ? std::atan2(dy, dx) : target.theta_rad;
  const double turn = std::clamp(wrap(heading_goal - robot.pose.theta_rad), -config_.turn_speed_rad_s * dt,
                                 config_.turn_speed_rad_s * dt);
  robot.pose.theta_rad = wrap(robot.pose.theta_rad + turn);
  // Omnidirectional walk towards the target: full speed when facing it, half sideways or backwards.
  const double off = d > 1e-9 ? std::abs(wrap(std::atan2(dy, dx) - robot.pose.theta_rad)) : 0.0;
  const double limit = config_.max_speed_mps * speed_scale * (off < 0.5 ? 1.0 : 0.5);
  const double wanted = std::min(limit, std::sqrt(2.0 * config_.acceleration_mps2 * d));
  robot.speed_mps = std::min(wanted, robot.speed_mps + config_.acceleration_mps2 * dt);
  const double step = std::min(d, robot.speed_mps * dt);
  if (d > 1e-9) {
    robot.pose.x_m += step * dx / d;
    robot.pose.y_m += step * dy / d;
  }
}

void TeamWorld::step_ours(const TeamDecisions& decisions) {
  const team::GameInfo game = gc_.info();
  const bool moving = game.state == GameState::kReady || game.state == GameState::kPlaying;
  const bool playing = game.state == GameState::kPlaying;
  const bool may_kick = playing && (game.our_kickoff || kickoff_over());
  // The Palang holder, for the pass after our kick-off.
  int palang = 0;
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    if (decisions[static_cast<std::size_t>(p)].role == Role::kPalang &&
        !truth_.ours[static_cast<std::size_t>(p)].penalised) {
      palang = p;
    }
  }
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    RobotTruth& r = truth_.ours[static_cast<std::size_t>(p)];
    if (r.penalised || r.fallen || !moving) {
      r.speed_mps = 0.0;
      continue;
    }
    const RobotDecision& d = decisions[static_cast<std::size_t>(p)];
    const bool chaser = playing && (d.role == Role::kLeader || d.role == Role::kLeader2);
    if (!chaser) {
      if (d.role == Role::kNone) continue;
      // It walks to where it believes the target is: its localisation error shifts the true end point.
      const Pose2& e = localisation_error_[static_cast<std::size_t>(p)];
      move_robot(r, {d.target.x_m - e.x_m, d.target.y_m - e.y_m, d.target.theta_rad}, 1.0);
      continue;
    }
    // A Leader (or Leader2) goes behind the ball on the line of its kick and kicks. The first kick of
    // our kick-off is a pass to the Palang post, played once the Palang holder is near it (at the
    // latest kPassWait_s after the kick-off: a lead pass).
    double aim_x = config_.field.opponent_goal_x_m(), aim_y = 0.0;
    const bool pass = palang != 0 && palang != p && game.our_kickoff &&
                      game.secs_since_playing < config_.pass_window_s && !kicked_since_playing();
    bool hold = false;
    if (pass) {
      const RobotDecision& receiver = decisions[static_cast<std::size_t>(palang)];
      const team::Pose2& at = truth_.ours[static_cast<std::size_t>(palang)].pose;
      aim_x = receiver.target.x_m;
      aim_y = receiver.target.y_m;
      hold = std::hypot(at.x_m - aim_x, at.y_m - aim_y) > kReceiverReady_m &&
             game.secs_since_playing < kPassWait_s;
    }
    const double ax = aim_x - truth_.ball_x_m, ay = aim_y - truth_.ball_y_m;
    const double an = std::max(1e-9, std::hypot(ax, ay));
    const Pose2 behind{truth_.ball_x_m - kBallBehind_m * ax / an, truth_.ball_y_m - kBallBehind_m * ay / an,
                       std::atan2(ay, ax)};
    move_robot(r, behind, 1.0);
    const double to_ball = std::hypot(truth_.ball_x_m - r.pose.x_m, truth_.ball_y_m - r.pose.y_m);
    if (may_kick && !hold && to_ball <= config_.kick_distance_m &&
        time_s() - last_our_kick_s_ >= config_.kick_cooldown_s) {
      std::normal_distribution<double> angle_noise(0.0, kKickAngleNoise_rad);
      const double angle = std::atan2(ay, ax) + angle_noise(rng_);
      const double speed =
          pass ? std::min(config_.kick_speed_mps, std::sqrt(2.0 * config_.ball_deceleration_mps2 * an))
               : config_.kick_speed_mps;
      truth_.ball_vx_mps = speed * std::cos(angle);
      truth_.ball_vy_mps = speed * std::sin(angle);
      truth_.kicks += 1;
      truth_.passes += pass ? 1 : 0;
      truth_.last_kick_s = time_s();
      last_our_kick_s_ = time_s();
    }
  }
}

void TeamWorld::step_opponents() {
  if (!config_.opponents) return;
  const team::GameInfo game = gc_.info();
  if (game.state != GameState::kReady && game.state != GameState::kPlaying) return;
  const bool playing = game.state == GameState::kPlaying;
  const bool kicking = !game.our_kickoff;
  const bool may_kick = playing && (kicking || kickoff_over());
  int chaser = 0;
  double best = 1e9;
  if (playing) {
    for (int p = 2; p <= team::kMaxPlayers; ++p) {
      const RobotTruth& r = truth_.opponents[static_cast<std::size_t>(p)];
      if (r.penalised || r.fallen) continue;
      const double d = std::hypot(truth_.ball_x_m - r.pose.x_m, truth_.ball_y_m - r.pose.y_m);
      if (d < best) {
        best = d;
        chaser = p;
      }
    }
  }
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    RobotTruth& r = truth_.opponents[static_cast<std::size_t>(p)];
    if (r.penalised || r.fallen) {
      r.speed_mps = 0.0;
      continue;
    }
    if (p != chaser) {
      const double bx = playing ? truth_.ball_x_m : 0.0, by = playing ? truth_.ball_y_m : 0.0;
      move_robot(r, opponent_post(p, kicking, bx, by), 1.0);
      continue;
    }
    const double ax = config_.field.own_goal_x_m() - truth_.ball_x_m, ay = -truth_.ball_y_m;
    const double an = std::max(1e-9, std::hypot(ax, ay));
    move_robot(r, {truth_.ball_x_m - kBallBehind_m * ax / an, truth_.ball_y_m - kBallBehind_m * ay / an, kPi},
               0.9);
    if (may_kick && best <= config_.kick_distance_m &&
        time_s() - last_their_kick_s_ >= config_.kick_cooldown_s) {
      std::normal_distribution<double> angle_noise(0.0, 2 * kKickAngleNoise_rad);
      const double angle = std::atan2(ay, ax) + angle_noise(rng_);
      truth_.ball_vx_mps = config_.kick_speed_mps * 0.8 * std::cos(angle);
      truth_.ball_vy_mps = config_.kick_speed_mps * 0.8 * std::sin(angle);
      truth_.kicks += 1;
      truth_.last_kick_s = time_s();
      last_their_kick_s_ = time_s();
    }
  }
}

void TeamWorld::step_ball(bool* goal_for_us, bool* goal_for_them) {
  const double dt = config_.cycle_s;
  const double v = std::hypot(truth_.ball_vx_mps, truth_.ball_vy_mps);
  if (v <= 1e-9) return;
  const double nv = std::max(0.0, v - config_.ball_deceleration_mps2 * dt);
  truth_.ball_x_m += 0.5 * (v + nv) * dt * truth_.ball_vx_mps / v;
  truth_.ball_y_m += 0.5 * (v + nv) * dt * truth_.ball_vy_mps / v;
  truth_.ball_vx_mps *= nv / v;
  truth_.ball_vy_mps *= nv / v;
  const team::FieldGeometry& f = config_.field;
  if (std::abs(truth_.ball_x_m) > f.half_length_m() && std::abs(truth_.ball_y_m) < f.goal_width_m / 2) {
    if (truth_.ball_x_m > 0) {
      *goal_for_us = true;
      truth_.goals_for += 1;
    } else {
      *goal_for_them = true;
      truth_.goals_against += 1;
    }
  }
  if (!f.inside(truth_.ball_x_m, truth_.ball_y_m)) {  // out: put back inside the lines, at rest
    f.clamp_inside(&truth_.ball_x_m, &truth_.ball_y_m, 0.2);
    truth_.ball_vx_mps = truth_.ball_vy_mps = 0.0;
  }
}

void TeamWorld::place_for_state() {
  const GameState state = gc_.info().state;
  if (state == GameState::kReady || state == GameState::kSet) {
    truth_.ball_x_m = truth_.ball_y_m = truth_.ball_vx_mps = truth_.ball_vy_mps = 0.0;
  }
}

void TeamWorld::step(const TeamDecisions& decisions) {
  step_ours(decisions);
  step_opponents();
  bool goal_for_us = false, goal_for_them = false;
  if (gc_.info().state == GameState::kPlaying) step_ball(&goal_for_us, &goal_for_them);
  ++cycle_;
  gc_.advance(time_s(), goal_for_us, goal_for_them);
  truth_.goalkeeper = gc_.goalkeeper();
  if (gc_.state_changed()) place_for_state();
  for (int side = 0; side < 2; ++side) {
    for (int p = 1; p <= team::kMaxPlayers; ++p) {
      RobotTruth& r = (side == 0 ? truth_.ours : truth_.opponents)[static_cast<std::size_t>(p)];
      const bool penalised = gc_.penalised(p, side == 1);
      if (penalised && !r.penalised) {  // removed to the side line
        r.pose = {(side == 0 ? -1.0 : 1.0) * (0.5 + 0.6 * p), -3.4, kPi / 2};
        r.speed_mps = 0.0;
      } else if (!penalised && r.penalised) {  // back in at the side line of its own half
        r.pose = {side == 0 ? -1.5 : 1.5, -3.0, kPi / 2};
      }
      r.penalised = penalised;
      r.fallen = gc_.fallen(p, side == 1);
    }
  }
  update_perception();
}

void TeamWorld::update_perception() {
  const double alpha = std::exp(-config_.cycle_s / config_.localisation_correlation_s);
  const double drive = std::sqrt(std::max(0.0, 1.0 - alpha * alpha));
  std::normal_distribution<double> unit(0.0, 1.0);
  const double t = time_s();
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    const auto i = static_cast<std::size_t>(p);
    Pose2& e = localisation_error_[i];
    e.x_m = alpha * e.x_m + drive * config_.localisation_std_m * unit(rng_);
    e.y_m = alpha * e.y_m + drive * config_.localisation_std_m * unit(rng_);
    e.theta_rad = alpha * e.theta_rad + drive * kHeadingNoise_rad * unit(rng_);
    const RobotTruth& r = truth_.ours[i];
    team::TeammateState& s = perceived_[i];
    s.player = p;
    s.pose = {r.pose.x_m + e.x_m, r.pose.y_m + e.y_m, wrap(r.pose.theta_rad + e.theta_rad)};
    s.pose_std_m = config_.localisation_std_m;
    s.fallen = r.fallen;
    s.penalised = r.penalised;
    s.intention = Role::kNone;
    s.heard_age_s = 0.0;
    const double dx = truth_.ball_x_m - r.pose.x_m, dy = truth_.ball_y_m - r.pose.y_m;
    const double d = std::hypot(dx, dy);
    const bool visible =
        !r.penalised && !r.fallen && d <= config_.ball_range_m &&
        (d < 0.3 || std::abs(wrap(std::atan2(dy, dx) - r.pose.theta_rad)) <= config_.ball_fov_rad / 2);
    const double nx = unit(rng_),
                 ny = unit(rng_);  // drawn every cycle: the stream does not depend on visibility
    if (visible) {
      const double std_m = config_.ball_noise_std_m + config_.ball_noise_per_m * d;
      s.ball_x_m = truth_.ball_x_m + e.x_m + std_m * nx;
      s.ball_y_m = truth_.ball_y_m + e.y_m + std_m * ny;
      ball_last_seen_s_[i] = t;
    }
    s.ball_seen = ball_last_seen_s_[i] > -1e8;
    s.ball_age_s = s.ball_seen ? t - ball_last_seen_s_[i] : 1e9;
  }
}

team::TeammateState TeamWorld::perception(int player) const {
  if (player < 1 || player > team::kMaxPlayers) throw std::invalid_argument("TeamWorld: no player");
  return perceived_[static_cast<std::size_t>(player)];
}

}  // namespace naoloop::team_sim
