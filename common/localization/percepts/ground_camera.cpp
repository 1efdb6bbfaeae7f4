#include "localization/percepts/ground_camera.h"

#include <algorithm>
#include <cmath>

namespace naoloop::percepts {

std::optional<Eigen::Vector2d> GroundCamera::pixel_of_ground(const Eigen::Vector2d& ground_m) const {
  const Eigen::Vector3d optical =
      robot_from_optical.inverse() * Eigen::Vector3d(ground_m.x(), ground_m.y(), 0.0);
  Eigen::Vector2d uv;
  if (!intrinsics.project(optical.data(), uv.data())) return std::nullopt;
  if (!intrinsics.inside_image(uv)) return std::nullopt;
  // Far outside the field of view the distortion polynomial folds back into the image; such a
  // point is not seen: its pixel's ray is another one.
  const std::optional<Eigen::Vector2d> xy = intrinsics.try_undistort(uv);
  const Eigen::Vector2d expected(optical.x() / optical.z(), optical.y() / optical.z());
  if (!xy || (*xy - expected).norm() > 1e-6 * (1.0 + expected.norm())) return std::nullopt;
  return uv;
}

std::optional<Eigen::Vector3d> GroundCamera::ray_of_pixel(const Eigen::Vector2d& uv_px) const {
  const std::optional<Eigen::Vector2d> xy = intrinsics.try_undistort(uv_px);
  if (!xy) return std::nullopt;
  return robot_from_optical.rotation * Eigen::Vector3d(xy->x(), xy->y(), 1.0);
}

std::optional<Eigen::Vector2d> GroundCamera::ground_of_pixel(const Eigen::Vector2d& uv_px) const {
  const std::optional<Eigen::Vector3d> r = ray_of_pixel(uv_px);
  if (!r || !(r->z() < -kMinRaySlope * r->norm())) return std::nullopt;
  const Eigen::Vector3d c = centre_m();
  const double s = -c.z() / r->z();
  return (c + s * *r).head<2>();
}

kinematics::Transformd robot_from_optical_in_stance(const kinematics::NaoModel& model,
                                                    kinematics::CameraId camera, const double* left_leg_rad,
                                                    const double* head_rad, const double* correction_rpy_rad,
                                                    const double* torso_tilt_rp_rad) {
  using kinematics::Transformd;
  const Transformd sole_from_torso = model.torso_in_sole(kinematics::Leg::kLeft, left_leg_rad);
  const Transformd robot_from_sole =
      Transformd::FromTranslation({-sole_from_torso.translation.x(), -sole_from_torso.translation.y(), 0.0});
  const Transformd tilt = Transformd::FromRotation(kinematics::rotation_y(torso_tilt_rp_rad[1]) *
                                                   kinematics::rotation_x(torso_tilt_rp_rad[0]));
  return tilt * robot_from_sole * sole_from_torso *
         model.optical_in_torso(camera, head_rad, correction_rpy_rad);
}

namespace {

// Roll and pitch (Z-Y-X Euler angles, yaw dropped) of a rotation.
Eigen::Vector2d roll_pitch_of(const Eigen::Matrix3d& r) {
  return {std::atan2(r(2, 1), r(2, 2)), std::asin(std::clamp(-r(2, 0), -1.0, 1.0))};
}

Eigen::Matrix3d tilt_of(const Eigen::Vector2d& roll_pitch_rad) {
  return kinematics::rotation_y(roll_pitch_rad.y()) * kinematics::rotation_x(roll_pitch_rad.x());
}

}  // namespace

kinematics::Transformd robot_from_optical_measured(const kinematics::NaoModel& model,
                                                   kinematics::CameraId camera, const double* left_leg_rad,
                                                   const double* right_leg_rad, const double* head_rad,
                                                   const double* correction_rpy_rad,
                                                   const double* torso_roll_pitch_rad,
                                                   std::optional<kinematics::Leg> support_leg) {
  using kinematics::Leg;
  using kinematics::Transformd;
  const Eigen::Vector2d board(torso_roll_pitch_rad[0], torso_roll_pitch_rad[1]);
  const Eigen::Matrix3d board_tilt = tilt_of(board);
  const Transformd left = model.torso_in_sole(Leg::kLeft, left_leg_rad);
  const Transformd right = model.torso_in_sole(Leg::kRight, right_leg_rad);
  if (!support_leg) {
    const double left_z = (board_tilt * left.inverse().translation).z();
    const double right_z = (board_tilt * right.inverse().translation).z();
    support_leg = left_z <= right_z ? Leg::kLeft : Leg::kRight;
  }
  const Transformd& support = *support_leg == Leg::kLeft ? left : right;
  const Eigen::Vector2d chain = roll_pitch_of(support.rotation);
  const bool flat = (chain - board).cwiseAbs().maxCoeff() <= kFlatFootAgreementRad;
  const Eigen::Matrix3d tilt = flat ? tilt_of(chain) : board_tilt;
  Transformd robot_from_torso = Transformd::FromRotation(tilt);
  robot_from_torso.translation = Eigen::Vector3d(0.0, 0.0, -(tilt * support.inverse().translation).z());
  return robot_from_torso * model.optical_in_torso(camera, head_rad, correction_rpy_rad);
}

}  // namespace naoloop::percepts
