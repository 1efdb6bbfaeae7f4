#include "localization/percept_sim/ball_script.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace naoloop::percept_sim {
namespace {

void check(const BallScriptParameters& p) {
  if (!(p.kick_period_s > 0.0) || !(p.roll_speed_mps > 0.0) || !(p.team_message_period_s > 0.0)) {
    throw std::invalid_argument("ball script: periods and the roll speed must be positive");
  }
  if (!(p.team_ball_stddev_m >= 0.0))
    throw std::invalid_argument("ball script: team_ball_stddev_m must be >= 0");
  if (!(p.team_seen_probability >= 0.0 && p.team_seen_probability <= 1.0)) {
    throw std::invalid_argument("ball script: team_seen_probability must be in [0, 1]");
  }
}

// Where a ball rolling from `from` to `to` at speed is `since_kick_s` after the kick.
Eigen::Vector2d rolled(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double speed_mps,
                       double since_kick_s) {
  const double distance = (to - from).norm();
  if (distance <= 0.0) return to;
  const double share = std::min(1.0, speed_mps * since_kick_s / distance);
  return from + share * (to - from);
}

}  // namespace

std::vector<BallSample> simulate_ball(const std::vector<double>& times_s, const field::FieldDimensions& field,
                                      const BallScriptParameters& p, std::uint64_t seed) {
  check(p);
  std::mt19937_64 rng(seed * 7919 + 11);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();
  int kicks = 0;
  int message = -1;
  std::optional<TeamBall> team;
  std::vector<BallSample> out;
  out.reserve(times_s.size());
  for (const double t : times_s) {
    while (t >= (kicks + 1) * p.kick_period_s) {
      from = rolled(from, to, p.roll_speed_mps, p.kick_period_s);
      to = {field.half_length_m() * uniform(rng), field.half_width_m() * uniform(rng)};
      ++kicks;
    }
    BallSample s;
    s.true_position_m = kicks == 0 ? to : rolled(from, to, p.roll_speed_mps, t - kicks * p.kick_period_s);
    const int this_message = static_cast<int>(std::floor(t / p.team_message_period_s));
    if (this_message != message) {
      message = this_message;
      team.reset();
      if (unit(rng) < p.team_seen_probability) {
        const Eigen::Vector2d error(normal(rng), normal(rng));
        const bool rolling = kicks > 0 && (s.true_position_m - to).norm() > 0.0;
        team = TeamBall{s.true_position_m + p.team_ball_stddev_m * error, p.team_ball_stddev_m, rolling};
      }
    }
    s.team = team;
    out.push_back(s);
  }
  return out;
}

}  // namespace naoloop::percept_sim
