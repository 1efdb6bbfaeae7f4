// Where a robot believes its camera is: the NAO's kinematic chain at the measured joint angles,
// tilted by the measured torso angles, corrected by the robot's calibration offsets (the camera's
// roll, pitch and yaw), as a GroundCamera in the robot frame (common/localization/percepts/README.md).
// And the covariance model that robot's offsets call for. No DDS types here but the messages read.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>

#include "calibration/camera/pinhole_camera.h"
#include "calibration/offsets/robot_offsets.h"
#include "localization/percepts/covariance_model.h"
#include "localization/percepts/ground_camera.h"
#include "motion.h"
#include "platform/kinematics/nao_model.h"
#include "robot_state.h"

namespace naoloop::feature_detection {

// The legs' (kLeftLegJointNames / kRightLegJointNames order) and the head's (HeadYaw, HeadPitch)
// angles of a joint state: its calibrated positions (position_rad, joint offsets applied).
struct StanceAngles {
  std::array<double, kinematics::kLegJoints> left_leg_rad{};
  std::array<double, kinematics::kLegJoints> right_leg_rad{};
  std::array<double, 2> head_rad{};
};
StanceAngles stance_angles(const msg::JointState& joints);

// The foot that carries the robot (more of the weight on its pressure sensors); empty when the feet
// carry less than kMinSupportKg together (the robot is lifted or lies).
inline constexpr double kMinSupportKg = 0.5;
std::optional<kinematics::Leg> support_leg(const msg::FootPressure& feet);

// T_robot_optical of camera `id` (percepts::robot_from_optical_measured): the torso placed by the
// support leg's chain (the foot pressure's; without it, the lower sole), checked against its
// measured roll and pitch (zero without an inertial state), the head's angles and the offsets'
// camera correction, at `intrinsics`.
percepts::GroundCamera believed_camera(const kinematics::NaoModel& model, kinematics::CameraId id,
                                       const camera::CameraIntrinsics& intrinsics,
                                       const msg::JointState& joints,
                                       const std::optional<msg::InertialState>& inertial,
                                       const std::optional<msg::FootPressure>& feet,
                                       const offsets::RobotOffsets& offsets);

// The camera's correction from the offsets (roll, pitch, yaw).
std::array<double, 3> camera_correction_rad(const offsets::RobotOffsets& offsets, kinematics::CameraId id);

}  // namespace naoloop::feature_detection
