#include "localization/self_locator/game_resets.h"

#include <stdexcept>
#include <string>

namespace naoloop::self_locator {

const char* reset_name(Reset reset) { return reset == Reset::kInitial ? "initial" : "penalty_reentry"; }

std::vector<field::FieldPose> initial_touchline_poses(const field::FieldDimensions& field, int player) {
  if (player < 1 || player > 5) {
    throw std::invalid_argument("initial_touchline_poses: player must be 1..5, got " +
                                std::to_string(player));
  }
  const double x_m = -field.length_m / 2 + 0.5 + 0.75 * (player - 1);
  const double y_m = field.width_m / 2;
  return {{x_m, y_m, -field::kPi / 2}, {x_m, -y_m, field::kPi / 2}};
}

std::optional<Reset> GameResets::on_packet(const GameView& view) {
  const std::optional<GameView> last = last_;
  last_ = view;
  const bool in_initial = view.phase == GamePhase::kInitial;
  if (in_initial && (!last || last->phase != GamePhase::kInitial)) return Reset::kInitial;
  if (!in_initial && last && last->penalised && !view.penalised) return Reset::kPenaltyReentry;
  return std::nullopt;
}

}  // namespace naoloop::self_locator
