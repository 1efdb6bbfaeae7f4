#include "motion/physics/fsr_distribution.h"

#include <algorithm>

#include "motion/physics/physics_config.h"

namespace naoloop::physics {

std::array<double, 4> distribute_to_fsrs(Side side, const std::vector<FootContact>& contacts) {
  const std::array<Eigen::Vector2d, 4> p = fsr_positions_m(side);
  // Rectangle: front x from FL/FR, rear x from RL/RR, left y from FL/RL, right y from FR/RR.
  const double x_front = 0.5 * (p[0].x() + p[1].x()), x_rear = 0.5 * (p[2].x() + p[3].x());
  const double y_left = 0.5 * (p[0].y() + p[2].y()), y_right = 0.5 * (p[1].y() + p[3].y());
  std::array<double, 4> kg{};
  for (const FootContact& contact : contacts) {
    if (contact.normal_force_n <= 0.0) continue;
    const double x = std::clamp(contact.point_m.x(), x_rear, x_front);
    const double y = std::clamp(contact.point_m.y(), y_right, y_left);
    const double u = (x - x_rear) / (x_front - x_rear);   // 1 at the front
    const double v = (y - y_right) / (y_left - y_right);  // 1 at the left
    const double f = contact.normal_force_n / kGravityM_S2;
    kg[0] += f * u * v;                  // front-left
    kg[1] += f * u * (1.0 - v);          // front-right
    kg[2] += f * (1.0 - u) * v;          // rear-left
    kg[3] += f * (1.0 - u) * (1.0 - v);  // rear-right
  }
  return kg;
}

}  // namespace naoloop::physics
