#include "motion/match_sim/match_referee.h"

#include <algorithm>
#include <cmath>

#include "motion/match_sim/match_team.h"

namespace naoloop::match_sim {

namespace {

constexpr double kPenaltyMarkDistanceM = 1.3;  // from the goal line (SPL rules, config/field)

bool in_a_half(team::GameState state) {
  return state != team::GameState::kInitial && state != team::GameState::kFinished;
}

}  // namespace

match_world::FieldPose penalty_reentry_point(double ball_y_m, const std::vector<Eigen::Vector2d>& occupied) {
  constexpr double kSpacingM = 0.4, kClearM = 0.35;
  const double side = ball_y_m > 0.0 ? -1.0 : 1.0;  // the touchline farther from the ball
  const Eigen::Vector2d first(-(match_world::kFieldLengthM / 2 - kPenaltyMarkDistanceM),
                              side * match_world::kFieldWidthM / 2);
  Eigen::Vector2d place = first;
  for (int k = 0; k < 8; ++k) {  // up to the goal line's corner
    place = first - Eigen::Vector2d(k * kSpacingM, 0.0);
    const bool free = std::none_of(occupied.begin(), occupied.end(),
                                   [&](const Eigen::Vector2d& p) { return (p - place).norm() < kClearM; });
    if (free) break;
  }
  return {place.x(), place.y(), -side * M_PI / 2};
}

MatchReferee::MatchReferee(int robots, const RefereeConfig& config)
    : config_(config),
      lying_s_(static_cast<std::size_t>(robots), 0.0),
      penalised_(static_cast<std::size_t>(robots), false) {}

void MatchReferee::on_cycle(const match_world::WorldTruth& truth, match_world::MatchWorld& world,
                            MatchTeam& team) {
  for (std::size_t k = 0; k < lying_s_.size(); ++k) {
    const int player = static_cast<int>(k) + 1;
    lying_s_[k] = truth.robots[k].fallen ? lying_s_[k] + config_.cycle_s : 0.0;
    if (config_.pickup_after_s > 0.0 && lying_s_[k] >= config_.pickup_after_s && !team.penalised(player) &&
        in_a_half(team.state())) {
      team.call_penalty(player, team.penalty_s());
      ++counts_.pickups;
    }
    const bool penalised = team.penalised(player);
    if (penalised && !penalised_[k]) {
      std::vector<Eigen::Vector2d> occupied;
      for (std::size_t j = 0; j < truth.robots.size(); ++j)
        if (j != k) occupied.push_back(truth.robots[j].torso_in_world.translation().head<2>());
      for (const match_world::FieldPose& o : world.opponent_poses()) occupied.emplace_back(o.x_m, o.y_m);
      world.carry_robot(static_cast<int>(k), penalty_reentry_point(truth.ball.position_m.y(), occupied));
      lying_s_[k] = 0.0;
      ++counts_.carried;
    }
    penalised_[k] = penalised;
  }
}

}  // namespace naoloop::match_sim
