// The cart-table model of a biped (Kajita et al. 2003), one horizontal axis at a time, discretised
// at the control cycle T with the CoM jerk held constant over a cycle.
//
//   state  x(k) = [c, c', c'']       CoM position (m), velocity (m/s), acceleration (m/s^2) along
//                                    the axis, in the walk's ground frame (x forward or y left,
//                                    origin on the floor; z up, the floor at z = 0)
//   input  u(k) = c'''               CoM jerk (m/s^3) over cycle k
//   output p(k) = c - (z_c / g) c''  the zero moment point on the floor (m)
//
//   x(k+1) = A x(k) + B u(k),  p(k) = C x(k)
//   A = [1 T T^2/2; 0 1 T; 0 0 1],  B = [T^3/6; T^2/2; T],  C = [1 0 -z_c/g]
//
// z_c is the CoM's height above the floor, held constant (the table's height).
#pragma once

#include <Eigen/Core>

namespace naoloop::preview_walk {

inline constexpr double kGravity_m_s2 = 9.80665;

struct CartTable {
  Eigen::Matrix3d A;
  Eigen::Vector3d B;
  Eigen::RowVector3d C;
};

// Throws std::invalid_argument naming the figure when cycle_s or com_height_m is not a positive,
// finite number.
CartTable make_cart_table(double cycle_s, double com_height_m);

}  // namespace naoloop::preview_walk
