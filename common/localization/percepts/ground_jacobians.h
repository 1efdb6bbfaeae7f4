// How a ground point seen by a camera moves when the camera's orientation, the torso's tilt or the
// pixel is off by a little: the Jacobians the covariance models propagate. Frames: README.md.
//
// Derivation. The pixel's ray in the robot frame is r = R_ro (x_n, y_n, 1), R_ro the rotation of
// T_robot_optical, (x_n, y_n) the normalised undistorted image coordinates; the camera centre is C
// (height h = C_z). The ray meets the ground at
//     P = C + s r,   s = -C_z / r_z.
// Differentiating, ds = -(dC_z + s dr_z) / r_z, so for any change of C and r
//     dP = dC + s dr + r ds = G dC + s G dr,   G = I - r e_z^T / r_z   (G's z row is zero: P stays on
//     the ground).
// (1) A small rotation w (rad, robot-frame axis) of the camera about its own centre turns the ray,
//     dr = w x r = -[r]x w, dC = 0:
//         J_camera_robot = dP/dw = -s G [r]x = -G [P - C]x                               (2x3 of 3x3)
//     The calibration's roll, pitch, yaw are rotations about the camera BODY axes (x along the
//     optical axis, y left, z up), i.e. about the robot-frame axes R_rb e_x, R_rb e_y, R_rb e_z,
//     R_rb = R_ro R_ob, R_ob the fixed body->optical rotation: body x = optical z, body y = -optical
//     x, body z = -optical y. So J_camera_body = J_camera_robot R_rb.
// (2) A small tilt w of the torso about the robot frame's origin (on the ground below the torso)
//     turns the ray and moves the camera, dr = w x r, dC = w x C:
//         J_torso = dP/dw = -G ([C]x + s [r]x) = -G [P]x        (roll: column x, pitch: column y)
// (3) A pixel error (du, dv) changes the normalised coordinates by (dx_n, dy_n) = D^-1 (du, dv), D
//     the 2x2 derivative of the distortion model's pixel by (x, y) (camera::CameraIntrinsics::distort,
//     differentiated analytically below), and the ray by dr = R_ro (dx_n, dy_n, 0):
//         J_pixel = s G R_ro[:, 0:2] D^-1                                                  (2x2)
// Check on the camera's vertical plane (camera looking straight ahead, pitched down, a point at
// ground distance d): |dP/dpitch| = h / sin^2(depression) = (h^2 + d^2) / h, the classic
// sensitivity of a distance to a tilt; the lateral error of a yaw or roll grows with d.
#pragma once

#include <Eigen/Core>

#include "localization/percepts/ground_camera.h"

namespace naoloop::percepts {

// Everything the Jacobians of one pixel need: the ray, the ground point, the scale s.
struct GroundRay {
  Eigen::Vector3d ray;     // r, robot frame
  Eigen::Vector3d ground;  // P (z = 0), robot frame
  double scale = 0.0;      // s
};
// Empty when the pixel's ray does not meet the ground (GroundCamera::ground_of_pixel).
std::optional<GroundRay> ground_ray(const GroundCamera& camera, const Eigen::Vector2d& uv_px);

// (1): columns roll, pitch, yaw about the camera body axes.
Eigen::Matrix<double, 2, 3> jacobian_camera_rotation(const GroundCamera& camera, const GroundRay& g);
// (2): columns roll, pitch of the torso (robot frame x, y).
Eigen::Matrix<double, 2, 2> jacobian_torso_tilt(const GroundCamera& camera, const GroundRay& g);
// (3): columns u, v.
Eigen::Matrix<double, 2, 2> jacobian_pixel(const GroundCamera& camera, const GroundRay& g,
                                           const Eigen::Vector2d& uv_px);
// D: d(u, v) / d(x_n, y_n) of the camera model at normalised coordinates (x_n, y_n).
Eigen::Matrix2d distortion_derivative(const camera::CameraIntrinsics& intrinsics, const Eigen::Vector2d& xy);

}  // namespace naoloop::percepts
