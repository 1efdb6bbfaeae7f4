// Step adjustment from the capture point, for a push the preview plan did not foresee.
//
// The linear inverted pendulum over a ZMP p held on the support foot: with w = sqrt(g / z_c), the
// capture point  xi = c + c' / w  moves as  xi(t) = p + (xi(0) - p) e^(w t)  (the walk's ground
// frame, floor plane, m). At touchdown of the next foot the plan expects its own CoM's capture
// point; a push moves the measured one. The next foot is moved by the difference of the two
// predicted at touchdown, at most max_shift_m, so the robot steps under the push.
#pragma once

#include <Eigen/Core>

namespace naoloop::preview_walk {

struct CoMState2d {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();
};

// The capture point of `com` at `time_s` from now, with the ZMP held at `zmp_m`.
Eigen::Vector2d predicted_capture_point_m(const CoMState2d& com, const Eigen::Vector2d& zmp_m, double time_s,
                                          double com_height_m);

// Where the next foot goes: `planned_foot_m` moved by the capture point's deviation at touchdown
// (measured against planned CoM), clamped to max_shift_m in length. Throws std::invalid_argument
// for a time, height or shift that is not a finite number >= 0 (height > 0).
Eigen::Vector2d adjusted_foot_m(const Eigen::Vector2d& planned_foot_m, const CoMState2d& planned,
                                const CoMState2d& measured, const Eigen::Vector2d& support_zmp_m,
                                double time_to_touchdown_s, double com_height_m, double max_shift_m);

}  // namespace naoloop::preview_walk
