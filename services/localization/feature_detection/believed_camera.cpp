#include "localization/feature_detection/believed_camera.h"

#include <stdexcept>

#include "platform/robot/nao_joints.h"

namespace naoloop::feature_detection {

StanceAngles stance_angles(const msg::JointState& joints) {
  StanceAngles a;
  const auto at = [&joints](const char* name) {
    const std::optional<std::size_t> i = robot::joint_index(name);
    if (!i) throw std::logic_error(std::string("no joint ") + name);
    return joints.position_rad()[*i];
  };
  for (int k = 0; k < kinematics::kLegJoints; ++k) {
    const std::size_t i = static_cast<std::size_t>(k);
    a.left_leg_rad[i] = at(kinematics::kLeftLegJointNames[i]);
    // The NAO's hips share one yaw-pitch motor: the joint state has LHipYawPitch only.
    a.right_leg_rad[i] = k == 0 ? a.left_leg_rad[0] : at(kinematics::kRightLegJointNames[i]);
  }
  a.head_rad = {at(kinematics::kHeadJointNames[0]), at(kinematics::kHeadJointNames[1])};
  return a;
}

std::array<double, 3> camera_correction_rad(const offsets::RobotOffsets& offsets, kinematics::CameraId id) {
  return id == kinematics::CameraId::kTop ? offsets.camera_top_rpy_rad : offsets.camera_bottom_rpy_rad;
}

std::optional<kinematics::Leg> support_leg(const msg::FootPressure& feet) {
  const double left = feet.left_total_kg(), right = feet.right_total_kg();
  if (!(left + right >= kMinSupportKg)) return std::nullopt;  // also NaN
  return left >= right ? kinematics::Leg::kLeft : kinematics::Leg::kRight;
}

percepts::GroundCamera believed_camera(const kinematics::NaoModel& model, kinematics::CameraId id,
                                       const camera::CameraIntrinsics& intrinsics,
                                       const msg::JointState& joints,
                                       const std::optional<msg::InertialState>& inertial,
                                       const std::optional<msg::FootPressure>& feet,
                                       const offsets::RobotOffsets& offsets) {
  const StanceAngles a = stance_angles(joints);
  const std::array<double, 3> correction = camera_correction_rad(offsets, id);
  const std::array<double, 2> tilt =
      inertial ? std::array<double, 2>{inertial->torso_roll_rad(), inertial->torso_pitch_rad()}
               : std::array<double, 2>{};
  percepts::GroundCamera c;
  c.intrinsics = intrinsics;
  c.robot_from_optical = percepts::robot_from_optical_measured(
      model, id, a.left_leg_rad.data(), a.right_leg_rad.data(), a.head_rad.data(), correction.data(),
      tilt.data(), feet ? support_leg(*feet) : std::nullopt);
  return c;
}

}  // namespace naoloop::feature_detection
