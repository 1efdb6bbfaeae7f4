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
#include "platform/kinematics/nao_model.h"
#include "robot_state.h"

namespace naoloop::feature_detection {

// The left leg (kLeftLegJointNames order) and head (HeadYaw, HeadPitch) angles of a joint state:
// its calibrated positions (position_rad, joint offsets applied).
struct StanceAngles {
  std::array<double, kinematics::kLegJoints> left_leg_rad{};
  std::array<double, 2> head_rad{};
};
StanceAngles stance_angles(const msg::JointState& joints);

// T_robot_optical of camera `id`: the stance, the offsets' camera correction, the torso's measured
// roll and pitch (offset applied; zero without an inertial state), at `intrinsics`.
percepts::GroundCamera believed_camera(const kinematics::NaoModel& model, kinematics::CameraId id,
                                       const camera::CameraIntrinsics& intrinsics,
                                       const msg::JointState& joints,
                                       const std::optional<msg::InertialState>& inertial,
                                       const offsets::RobotOffsets& offsets);

// The camera's correction from the offsets (roll, pitch, yaw).
std::array<double, 3> camera_correction_rad(const offsets::RobotOffsets& offsets, kinematics::CameraId id);

}  // namespace naoloop::feature_detection
