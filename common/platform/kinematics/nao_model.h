// The NAO's calibration chains on top of a RobotModel: sole -> torso -> head -> camera, both legs.
//
// Frames (names as in config/robots/nao.urdf and the public NAO URDF):
//   torso            the body frame: x forward, y left, z up, at the torso's kinematic origin.
//   l_sole, r_sole   on each sole, below the ankle, x forward, z up (feet flat: parallel to the ground).
//   CameraTop_frame, CameraBottom_frame  camera body frames: x along the optical axis, y left, z up.
//   CameraTop_optical_frame, CameraBottom_optical_frame  OpenCV camera frames: x right, y down,
//                    z forward (along the optical axis). Pixels come from points in these frames.
// Camera rotation corrections are applied in the camera body frame (x: roll about the optical axis,
// y: tilt, z: pan) as R = Rz(z) * Ry(y) * Rx(x), right after the nominal head -> camera transform:
//   T_torso_optical = T_torso_camera(head) * Rot(correction) * T_camera_optical.
// A URDF without the optical frames gets the standard camera -> optical rotation (URDF rpy
// -pi/2, 0, -pi/2).
//
// HipYawPitch: the NAO has one motor and one encoder for LHipYawPitch and RHipYawPitch. Both leg
// arrays below start with the hip yaw-pitch angle of that leg; the caller decides how the two
// are coupled (the calibration applies one shared offset to both).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "platform/kinematics/robot_model.h"

namespace naoloop::kinematics {

enum class Leg { kLeft, kRight };
enum class CameraId { kTop, kBottom };

inline constexpr int kLegJoints = 6;
// Leg joint order in leg arrays, hip to ankle.
inline constexpr std::array<const char*, kLegJoints> kLeftLegJointNames = {
    "LHipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll"};
inline constexpr std::array<const char*, kLegJoints> kRightLegJointNames = {
    "RHipYawPitch", "RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll"};
inline constexpr std::array<const char*, 2> kHeadJointNames = {"HeadYaw", "HeadPitch"};

const char* camera_name(CameraId camera);            // "top" / "bottom" (the keys of config/cameras/*.yaml)
CameraId camera_from_name(const std::string& name);  // throws std::invalid_argument

struct NaoFrameNames {
  std::string torso = "torso";
  std::string left_sole = "l_sole";
  std::string right_sole = "r_sole";
  std::string top_camera = "CameraTop_frame";
  std::string top_optical = "CameraTop_optical_frame";
  std::string bottom_camera = "CameraBottom_frame";
  std::string bottom_optical = "CameraBottom_optical_frame";
};

class NaoModel {
 public:
  // Throws std::runtime_error when a needed frame or joint is missing.
  explicit NaoModel(RobotModel model, NaoFrameNames frames = {});
  static NaoModel load(const std::string& urdf_path, NaoFrameNames frames = {});
  // config/robots/nao.urdf.
  static NaoModel load_default();

  const RobotModel& robot() const { return robot_; }
  const NaoFrameNames& frames() const { return frames_; }
  // The camera body and optical frame names for a camera.
  const std::string& camera_frame(CameraId camera) const;
  const std::string& optical_frame(CameraId camera) const;

  // T_sole_torso for the leg's six joint angles (kLeftLegJointNames / kRightLegJointNames order).
  template <typename T>
  Transform<T> torso_in_sole(Leg leg, const T* leg_angles) const {
    return leg == Leg::kLeft ? left_sole_torso_.transform(leg_angles, left_slots_)
                             : right_sole_torso_.transform(leg_angles, right_slots_);
  }
  template <typename T>
  Transform<T> sole_in_torso(Leg leg, const T* leg_angles) const {
    return torso_in_sole(leg, leg_angles).inverse();
  }

  // T_torso_optical for head angles (HeadYaw, HeadPitch) and a camera rotation correction
  // (x, y, z in rad, see the file comment); correction may be nullptr for none.
  template <typename T>
  Transform<T> optical_in_torso(CameraId camera, const T* head_angles, const T* correction_xyz) const {
    const int c = camera == CameraId::kTop ? 0 : 1;
    Transform<T> t = torso_camera_[c].transform(head_angles, head_slots_[c]);
    if (correction_xyz != nullptr) {
      t = t * Transform<T>::FromRotation(rotation_z(correction_xyz[2]) * rotation_y(correction_xyz[1]) *
                                         rotation_x(correction_xyz[0]));
    }
    return t * camera_optical_[c].cast<T>();
  }

  // In-place forms, out = out * T (robot_model.h: KinematicChain::append_to), for long products on
  // ceres::Jet: T_sole_torso, T_torso_sole and T_torso_optical as above.
  template <typename T>
  void append_torso_in_sole(Leg leg, const T* leg_angles, Transform<T>& out) const {
    if (leg == Leg::kLeft) {
      left_sole_torso_.append_to(out, leg_angles, left_slots_);
    } else {
      right_sole_torso_.append_to(out, leg_angles, right_slots_);
    }
  }
  template <typename T>
  void append_sole_in_torso(Leg leg, const T* leg_angles, Transform<T>& out) const {
    const int l = leg == Leg::kLeft ? 0 : 1;
    torso_sole_[l].append_to(out, leg_angles, torso_sole_slots_[l]);
  }
  template <typename T>
  void append_optical_in_torso(CameraId camera, const T* head_angles, const T* correction_xyz,
                               Transform<T>& out) const {
    const int c = camera == CameraId::kTop ? 0 : 1;
    torso_camera_[c].append_to(out, head_angles, head_slots_[c]);
    if (correction_xyz != nullptr) {  // R = Rz(z) * Ry(y) * Rx(x)
      post_rotate_about_axis(out.rotation, 2, correction_xyz[2]);
      post_rotate_about_axis(out.rotation, 1, correction_xyz[1]);
      post_rotate_about_axis(out.rotation, 0, correction_xyz[0]);
    }
    post_multiply(out, camera_optical_[c]);
  }

  // The fixed transform from camera body frame to optical frame.
  const Transformd& camera_to_optical(CameraId camera) const {
    return camera_optical_[camera == CameraId::kTop ? 0 : 1];
  }

  // Joint limits of a named joint (rad); throws when the joint has none.
  std::array<double, 2> limits_rad(const std::string& joint) const;

 private:
  RobotModel robot_;
  NaoFrameNames frames_;
  KinematicChain left_sole_torso_, right_sole_torso_;
  std::vector<int> left_slots_, right_slots_;
  std::array<KinematicChain, 2> torso_sole_;  // torso -> l_sole, torso -> r_sole
  std::array<std::vector<int>, 2> torso_sole_slots_;
  std::array<KinematicChain, 2> torso_camera_;
  std::array<std::vector<int>, 2> head_slots_;
  std::array<Transformd, 2> camera_optical_;
};

// Where the template holds the feet. The feet frame F: origin on the ground midway between the
// feet, x forward, y to the robot's left, z up (B-Human's robot frame). Soles flat, pointing forward.
struct FeetPlacement {
  Transformd left_sole_in_feet = Transformd::FromTranslation({0.0, 0.05, 0.0});    // T_F_lsole
  Transformd right_sole_in_feet = Transformd::FromTranslation({0.0, -0.05, 0.0});  // T_F_rsole
};

}  // namespace naoloop::kinematics
