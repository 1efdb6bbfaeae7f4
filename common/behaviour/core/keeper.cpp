#include "behaviour/core/keeper.h"

#include <algorithm>
#include <cmath>

namespace naoloop::behaviour {

team::Pose2 keeper_place(const TeamBall& ball, const team::FieldGeometry& field, const KeeperParameters& k) {
  constexpr double kMinInFront_m = 0.1;
  const double gx = field.own_goal_x_m();
  const double dx = ball.x_m - gx;
  const double dy = ball.y_m;
  const double n = std::hypot(dx, dy);
  if (!ball.known || dx <= 0.0 || n < 1e-9) return {gx + k.distance_from_goal_m, 0.0, 0.0};
  double along_m = k.distance_from_goal_m;
  if (std::abs(dy / n) * along_m > k.max_abs_y_m) along_m = k.max_abs_y_m / std::abs(dy / n);
  const double x = std::max(gx + kMinInFront_m, gx + along_m * dx / n);
  const double y = along_m * dy / n;
  return {x, y, std::atan2(ball.y_m - y, ball.x_m - x)};
}

}  // namespace naoloop::behaviour
