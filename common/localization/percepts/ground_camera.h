// A camera above the flat ground: the pixel of a ground point and the ground point of a pixel, both
// through the project's one camera model (camera::CameraIntrinsics). Frames: README.md.
//
// A ground point P = (x, y, 0) in the robot frame is seen at the pixel of its optical-frame
// coordinates T_optical_robot * P. Back-projection: the pixel's normalised undistorted coordinates
// (x_n, y_n) give the ray r = R_robot_optical * (x_n, y_n, 1) from the camera centre C; the ray
// meets the ground at P = C + s r, s = -C_z / r_z, when it points down (r_z < 0).
#pragma once

#include <Eigen/Core>
#include <optional>

#include "calibration/camera/pinhole_camera.h"
#include "platform/kinematics/nao_model.h"
#include "platform/kinematics/rigid_transform.h"

namespace naoloop::percepts {

// The least downward slope of a ray that is taken to meet the ground (r_z / |r| < -kMinRaySlope):
// flatter rays meet it so far away that no feature there could be told apart.
inline constexpr double kMinRaySlope = 1e-3;

struct GroundCamera {
  kinematics::Transformd robot_from_optical;  // T_robot_optical
  camera::CameraIntrinsics intrinsics;

  double height_m() const { return robot_from_optical.translation.z(); }
  Eigen::Vector3d centre_m() const { return robot_from_optical.translation; }
  // The pixel of a ground point (robot frame); empty behind the camera, outside the image, or where
  // the distortion folds a point from outside the field of view into the image.
  std::optional<Eigen::Vector2d> pixel_of_ground(const Eigen::Vector2d& ground_m) const;
  // The ray of a pixel in the robot frame, r = R_robot_optical (x_n, y_n, 1) (not unit length);
  // empty where the distortion cannot be inverted.
  std::optional<Eigen::Vector3d> ray_of_pixel(const Eigen::Vector2d& uv_px) const;
  // The ground point of a pixel; empty when its ray does not point down.
  std::optional<Eigen::Vector2d> ground_of_pixel(const Eigen::Vector2d& uv_px) const;
};

// Where the NAO's stance puts a camera: the left leg's joint angles (kLeftLegJointNames order, the
// right leg taken as its mirror), the head angles (HeadYaw, HeadPitch), the camera's rotation
// correction (roll, pitch, yaw about the camera body axes: the calibration's), and the torso's tilt
// (roll, pitch about the robot frame's x and y axes through its origin) on top of the stance.
// The robot frame's origin is put on the ground below the torso's origin.
kinematics::Transformd robot_from_optical_in_stance(const kinematics::NaoModel& model,
                                                    kinematics::CameraId camera, const double* left_leg_rad,
                                                    const double* head_rad, const double* correction_rpy_rad,
                                                    const double* torso_tilt_rp_rad);

// Where a camera is from what a robot measures while it stands or walks. The support foot stands
// flat on the ground: `support` says which (the foot that carries more of the weight by its pressure
// sensors); without it, the lower sole seen from the torso as the inertial board tilts it (AngleX /
// AngleY) is taken (worse while walking: the swing sole is only a few cm higher). The leg's kinematic chain
// from that sole gives the torso's roll and pitch against the ground and its height above it. The chain is
// the better measure of the tilt while walking (the inertial board's angles carry the gait's accelerations:
// several degrees; the chain of a flat foot: its joints' encoders), and it already holds the lean of the legs
// and of the gait (no tilt is added on top of it). Where the chain and the inertial board disagree by more
// than kFlatFootAgreementRad the foot is not flat (the robot tips over its edge, or lies): the board's angles
// orient the torso instead. The head chain and the camera's correction as above. The robot frame's origin is
// on the ground below the torso's origin, x along the torso's x projected on the ground.
//   T_robot_torso = [R_y(pitch) R_x(roll) | (0, 0, h)],  (roll, pitch, h) of T_sole_torso of the
//   support leg (its yaw dropped), or the board's (roll, pitch) with h of that sole.
inline constexpr double kFlatFootAgreementRad = 0.17;  // 10 deg: well beyond the board's error walking
kinematics::Transformd robot_from_optical_measured(const kinematics::NaoModel& model,
                                                   kinematics::CameraId camera, const double* left_leg_rad,
                                                   const double* right_leg_rad, const double* head_rad,
                                                   const double* correction_rpy_rad,
                                                   const double* torso_roll_pitch_rad,
                                                   std::optional<kinematics::Leg> support = std::nullopt);

}  // namespace naoloop::percepts
