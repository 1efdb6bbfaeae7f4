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

// The soles' contact with the carpet (MuJoCo condim 6: sliding, torsional and rolling friction; the
// contact takes the larger of the two geoms' coefficients, the floor's are smaller).
//  - sliding: 1.0, the floor's (rubber soles on the SPL carpet).
//  - torsional (a length: the torque about the contact normal is at most mu_t times the normal force):
//    Coulomb friction over a flat sole under uniform pressure resists a twist with mu r_mean F, r_mean
//    the mean distance of the sole's points from its centre, 0.048 m for this 158 x 88 mm sole; in
//    single support the pressure gathers under the front or rear half (r_mean about halves), and the
//    box's corner contacts already carry part of the twist through their sliding friction, so 0.025 m.
//  - rolling (a length as well): the carpet's pile gives way under the sole's edge; the centre of
//    pressure of a rolling edge moves by about the pile's compression, 0.5 mm.
inline constexpr double kFootSlidingFriction = 1.0;
inline constexpr double kFootTorsionalFrictionM = 0.025;
inline constexpr double kFootRollingFrictionM = 0.0005;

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
