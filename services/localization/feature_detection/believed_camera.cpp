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
    a.left_leg_rad[static_cast<std::size_t>(k)] =
        at(kinematics::kLeftLegJointNames[static_cast<std::size_t>(k)]);
  }
  a.head_rad = {at(kinematics::kHeadJointNames[0]), at(kinematics::kHeadJointNames[1])};
  return a;
}

std::array<double, 3> camera_correction_rad(const offsets::RobotOffsets& offsets, kinematics::CameraId id) {
  return id == kinematics::CameraId::kTop ? offsets.camera_top_rpy_rad : offsets.camera_bottom_rpy_rad;
}

percepts::GroundCamera believed_camera(const kinematics::NaoModel& model, kinematics::CameraId id,
                                       const camera::CameraIntrinsics& intrinsics,
                                       const msg::JointState& joints,
                                       const std::optional<msg::InertialState>& inertial,
                                       const offsets::RobotOffsets& offsets) {
  const StanceAngles a = stance_angles(joints);
  const std::array<double, 3> correction = camera_correction_rad(offsets, id);
  const std::array<double, 2> tilt =
      inertial ? std::array<double, 2>{inertial->torso_roll_rad(), inertial->torso_pitch_rad()}
               : std::array<double, 2>{};
  percepts::GroundCamera c;
  c.intrinsics = intrinsics;
  c.robot_from_optical = percepts::robot_from_optical_in_stance(
      model, id, a.left_leg_rad.data(), a.head_rad.data(), correction.data(), tilt.data());
  return c;
}

}  // namespace naoloop::feature_detection
