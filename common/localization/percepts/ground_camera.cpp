#include "localization/percepts/ground_camera.h"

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

}  // namespace naoloop::percepts
