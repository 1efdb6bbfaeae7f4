#include "motion/preview_walk/cart_table.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace naoloop::preview_walk {

CartTable make_cart_table(double cycle_s, double com_height_m) {
  if (!std::isfinite(cycle_s) || cycle_s <= 0.0)
    throw std::invalid_argument("cart-table: the cycle must be a positive number of seconds, not " +
                                std::to_string(cycle_s));
  if (!std::isfinite(com_height_m) || com_height_m <= 0.0)
    throw std::invalid_argument("cart-table: the CoM height must be a positive number of metres, not " +
                                std::to_string(com_height_m));
  const double t = cycle_s;
  CartTable m;
  m.A << 1.0, t, t * t / 2.0, 0.0, 1.0, t, 0.0, 0.0, 1.0;
  m.B << t * t * t / 6.0, t * t / 2.0, t;
  m.C << 1.0, 0.0, -com_height_m / kGravity_m_s2;
  return m;
}

}  // namespace naoloop::preview_walk
