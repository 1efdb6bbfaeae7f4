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

}  // namespace naoloop::percepts
