// The joint-target steps every walking engine shares (walking_engine.h): the LoLA stiffness of each
// joint, the balance controller's input, its offsets added to the IK angles and the joint limits, and
// the leg IK's angles written into the wire-order joint array.
//
// Offsets follow balance_controller.h (URDF/NAOqi signs); the clamp uses robot::joint_limits().
#pragma once

#include <array>

#include "motion/walk/leg_ik.h"
#include "motion/walk/walk_parameters.h"
#include "motion/walk/walking_engine.h"

namespace naoloop::walk {

// Leg, arm and head stiffness of every joint (out.stiffness).
void set_stiffness(double leg, double arm, double head, WalkOutput& out);

// What the balance controller sees this cycle: the sensors and the gait's mode, support, phase and
// reference angles from `out`.
stability::BalanceInput balance_input(const WalkSensors& sensors, const WalkOutput& out);

// out.balance's offsets added to out.position_rad, then every target clamped to its joint's limits
// (out.clamped_joints counts the clamped ones).
void add_balance_and_clamp(WalkOutput& out);
// The same with the robot's own limits (joint_limits_of()).
using JointLimitTable = std::array<robot::JointLimits, robot::kNumJoints>;
void add_balance_and_clamp(WalkOutput& out, const JointLimitTable& limits);
// Every joint's limits from the URDF's <limit lower upper> (robot::joint_limits() for a joint the
// URDF does not hold).
JointLimitTable joint_limits_of(const kinematics::RobotModel& robot);

// The 11 leg angles written into `q` (wire order; RHipYawPitch is not a motor and keeps q's value).
void write_legs(const LegAngles& legs, std::array<double, robot::kNumJoints>& q);
// The leg angles of a wire-order joint array (the right leg's [0] is LHipYawPitch: one motor for both).
LegAngles read_legs(const std::array<double, robot::kNumJoints>& q);

}  // namespace naoloop::walk
