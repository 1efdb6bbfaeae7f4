#include "motion/match_sim/match_referee.h"

#include <cmath>

#include "motion/match_sim/match_team.h"

namespace naoloop::match_sim {

namespace {

constexpr double kPenaltyMarkDistanceM = 1.3;  // from the goal line (SPL rules, config/field)

bool in_a_half(team::GameState state) {
  return state != team::GameState::kInitial && state != team::GameState::kFinished;
}

}  // namespace

match_world::FieldPose penalty_reentry_point(double, double ball_y_m) {
  const double x_m = -(match_world::kFieldLengthM / 2 - kPenaltyMarkDistanceM);
  const double side = ball_y_m > 0.0 ? -1.0 : 1.0;  // the touchline farther from the ball
  return {x_m, side * match_world::kFieldWidthM / 2, -side * M_PI / 2};
}

MatchReferee::MatchReferee(int robots, const RefereeConfig& config)
    : config_(config),
      lying_s_(static_cast<std::size_t>(robots), 0.0),
      penalised_(static_cast<std::size_t>(robots), false) {}

void MatchReferee::on_cycle(match_world::MatchWorld& world, MatchTeam& team) {
  const match_world::WorldTruth truth = world.truth();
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
      world.carry_robot(static_cast<int>(k),
                        penalty_reentry_point(truth.ball.position_m.x(), truth.ball.position_m.y()));
      lying_s_[k] = 0.0;
      ++counts_.carried;
    }
    penalised_[k] = penalised;
  }
}

}  // namespace naoloop::match_sim
