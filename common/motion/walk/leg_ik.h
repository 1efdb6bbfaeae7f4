// Inverse kinematics of both NAO legs with the one shared HipYawPitch motor.
//
// Input: the pose of each sole in the torso frame (T_torso_lsole, T_torso_rsole; frames as in
// kinematics/nao_model.h). Output: the 11 leg joint angles (HipYawPitch shared, 5 per leg) in
// kLeftLegJointNames / kRightLegJointNames order, RHipYawPitch equal to LHipYawPitch.
//
// Two legs of 6 joints with one joint shared have 11 degrees of freedom for 12 constraints (two sole
// poses), so one constraint is given up: the mean yaw of the two soles. Solved exactly (Newton steps on
// 11 equations in 11 unknowns, central-difference Jacobian, damped when a step does not reduce the
// error): both sole positions (6), each sole's tilt about its own x and y (4), and the yaw of the left
// sole relative to the right one (1). The mean yaw of the soles relative to the torso follows: with
// mirrored soles it is 0 (yaw_left = -yaw_right, as rUNSWift's Walk2014 turns), otherwise it deviates a
// little (about 0.03 rad at 0.3 rad of relative yaw with the feet 5 cm apart in x). Targets that come
// from the forward kinematics of a real pose (one HipYawPitch) are always met in full.
#pragma once

#include <array>

#include "platform/kinematics/nao_model.h"

namespace naoloop::walk {

struct LegAngles {
  std::array<double, kinematics::kLegJoints> left_rad{};   // kLeftLegJointNames order
  std::array<double, kinematics::kLegJoints> right_rad{};  // kRightLegJointNames order; [0] == left_rad[0]
};

struct LegIkResult {
  LegAngles angles;
  double max_residual = 0.0;  // m / rad, of the 11 equations
  bool converged = false;     // max_residual below 1e-9
};

class LegIk {
 public:
  // `model` must outlive the solver (it is kept by reference).
  explicit LegIk(const kinematics::NaoModel& model) : model_(model) {}

  // `start` is the first guess (the previous cycle's answer); nullptr: legs bent straight down.
  LegIkResult solve(const kinematics::Transformd& left_sole_in_torso,
                    const kinematics::Transformd& right_sole_in_torso,
                    const LegAngles* start = nullptr) const;

  // T_torso_sole of both legs for these angles (the forward kinematics the solver inverts).
  std::array<kinematics::Transformd, 2> soles_in_torso(const LegAngles& angles) const;

 private:
  const kinematics::NaoModel& model_;
};

}  // namespace naoloop::walk
