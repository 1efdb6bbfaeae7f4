// Inverse kinematics for a NAO standing with both feet fixed in the calibration template.
//
// Given the torso's roll and pitch in the feet frame, the height of the hip centre (midpoint of the
// two HipYawPitch joints) and the head angles, this finds the leg joint angles that put both soles
// exactly at their template places. With the two HipYawPitch joints coupled (one motor:
// RHipYawPitch = LHipYawPitch + right_minus_left_hyp_rad, normally 0) the legs have 11 degrees of
// freedom for 12 constraints, so the torso cannot be placed freely: its horizontal position and
// its yaw are solved for together with the joints (14 unknowns, 12 equations, damped minimum-norm
// Newton steps). The requested hip position and yaw are starting values that move as little as
// needed; roll, pitch and hip height are met exactly. (With parallel feet the torso can hardly
// yaw: the HipYawPitch joints yaw the two legs in opposite directions.)
// Angles are the TRUE joint angles of that stance (no calibration offsets).
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "platform/kinematics/nao_model.h"

namespace naoloop::kinematics {

struct StancePose {
  double torso_roll_rad = 0.0;   // torso orientation in the feet frame, URDF rpy
  double torso_pitch_rad = 0.0;  // positive: leaning forward
  double torso_yaw_rad = 0.0;    // start; adjusted, see above
  double hip_height_m = 0.20;    // hip centre above the ground
  double hip_forward_m = 0.0;    // hip centre's x in the feet frame (start; adjusted, see above)
  double head_yaw_rad = 0.0;
  double head_pitch_rad = 0.0;  // positive: looking down
};

struct StanceSolution {
  std::array<double, kLegJoints> left_leg_rad{};   // kLeftLegJointNames order
  std::array<double, kLegJoints> right_leg_rad{};  // kRightLegJointNames order
  std::array<double, 2> head_rad{};                // HeadYaw, HeadPitch
  Transformd torso_in_feet;                        // T_F_torso
  double max_residual = 0.0;                       // m / rad, of the foot constraints
  std::vector<std::string> limit_violations;       // "LKneePitch = 2.20 rad above 2.11 rad", ...

  bool within_limits() const { return limit_violations.empty(); }
  // Joint angles by name (legs incl. RHipYawPitch, head), radians.
  std::map<std::string, double> joint_angles_rad() const;
};

// Throws std::runtime_error when no stance reaches both feet (pose out of reach).
StanceSolution solve_stance(const NaoModel& model, const FeetPlacement& feet, const StancePose& pose,
                            double right_minus_left_hyp_rad = 0.0);

}  // namespace naoloop::kinematics
