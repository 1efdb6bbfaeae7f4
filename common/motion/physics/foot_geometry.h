// The NAO's foot as the physics model sees it: the contact box and the four FSR positions.
//
// Ankle frame (l_ankle / r_ankle): the frame of the AnkleRoll joint, x forward, y left, z up; the sole
// lies 45.11 mm below it (config/robots/nao.urdf). Figures:
//  - outline from the ankle: front 104 mm, back 54 mm, inner 44 mm, outer 44 mm (FACTS.md, the
//    pendulum model's foot);
//  - FSR positions: the public NAO URDF's LFoot/FSR/* and RFoot/FSR/* frames (the manufacturer's model).
// LoLA FSR order per foot: front-left, front-right, rear-left, rear-right.
#pragma once

#include <Eigen/Core>
#include <array>

namespace naoloop::physics {

inline constexpr double kSoleBelowAnkleM = 0.04511;
inline constexpr double kFootFrontM = 0.104;
inline constexpr double kFootBackM = 0.054;
inline constexpr double kFootHalfWidthM = 0.044;
inline constexpr double kFootBoxThicknessM = 0.012;  // contact box height above the sole

enum class Side { kLeft, kRight };

// FSR positions (x, y) in the ankle frame, LoLA order, metres.
inline std::array<Eigen::Vector2d, 4> fsr_positions_m(Side side) {
  if (side == Side::kLeft) {
    return {Eigen::Vector2d(0.07025, 0.0299), Eigen::Vector2d(0.07025, -0.0231),
            Eigen::Vector2d(-0.03025, 0.0299), Eigen::Vector2d(-0.02965, -0.0191)};
  }
  return {Eigen::Vector2d(0.07025, 0.0231), Eigen::Vector2d(0.07025, -0.0299),
          Eigen::Vector2d(-0.03025, 0.0191), Eigen::Vector2d(-0.02965, -0.0299)};
}

}  // namespace naoloop::physics
