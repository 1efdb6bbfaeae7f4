// Spreads the contact forces on one foot over its four FSRs.
//
// Each contact's normal force F at (x, y) in the ankle frame goes to the four sensors by bilinear
// weights over the rectangle their positions span (front/rear x, left/right y, averaged over the
// slightly uneven published positions): inside the rectangle the weights are positive, sum to one
// and keep the centre of pressure; outside, the point is first clamped to the rectangle (an FSR
// cannot read a negative force). Output in kilograms (F / kGravityM_S2), LoLA order.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "motion/physics/foot_geometry.h"

namespace naoloop::physics {

struct FootContact {
  Eigen::Vector2d point_m;  // in the ankle frame
  double normal_force_n = 0.0;
};

std::array<double, 4> distribute_to_fsrs(Side side, const std::vector<FootContact>& contacts);

}  // namespace naoloop::physics
