#include "localization/percepts/ground_jacobians.h"

#include <Eigen/LU>

namespace naoloop::percepts {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// G = I - r e_z^T / r_z.
Eigen::Matrix3d ground_projector(const Eigen::Vector3d& r) {
  Eigen::Matrix3d g = Eigen::Matrix3d::Identity();
  g.col(2) -= r / r.z();
  return g;
}

// R_ob, body coordinates to optical coordinates: its columns are the body axes in the optical frame
// (body x = optical z, body y = -optical x, body z = -optical y).
Eigen::Matrix3d optical_from_body() {
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d(0, 0, 1);
  r.col(1) = Eigen::Vector3d(-1, 0, 0);
  r.col(2) = Eigen::Vector3d(0, -1, 0);
  return r;
}

}  // namespace

std::optional<GroundRay> ground_ray(const GroundCamera& camera, const Eigen::Vector2d& uv_px) {
  const std::optional<Eigen::Vector3d> r = camera.ray_of_pixel(uv_px);
  if (!r || !(r->z() < -kMinRaySlope * r->norm())) return std::nullopt;
  GroundRay g;
  g.ray = *r;
  g.scale = -camera.centre_m().z() / r->z();
  g.ground = camera.centre_m() + g.scale * *r;
  g.ground.z() = 0.0;
  return g;
}

Eigen::Matrix<double, 2, 3> jacobian_camera_rotation(const GroundCamera& camera, const GroundRay& g) {
  const Eigen::Matrix3d robot_from_body = camera.robot_from_optical.rotation * optical_from_body();
  const Eigen::Matrix3d j = -g.scale * ground_projector(g.ray) * skew(g.ray) * robot_from_body;
  return j.topRows<2>();
}

Eigen::Matrix<double, 2, 2> jacobian_torso_tilt(const GroundCamera& /*camera*/, const GroundRay& g) {
  const Eigen::Matrix3d j = -ground_projector(g.ray) * skew(g.ground);
  return j.topLeftCorner<2, 2>();
}

Eigen::Matrix<double, 2, 2> jacobian_pixel(const GroundCamera& camera, const GroundRay& g,
                                           const Eigen::Vector2d& uv_px) {
  const Eigen::Vector2d xy = camera.intrinsics.undistort_to_normalized(uv_px);
  const Eigen::Matrix<double, 3, 2> ray_by_xy = camera.robot_from_optical.rotation.leftCols<2>();
  const Eigen::Matrix<double, 3, 2> j =
      g.scale * ground_projector(g.ray) * ray_by_xy * distortion_derivative(camera.intrinsics, xy).inverse();
  return j.topRows<2>();
}

Eigen::Matrix2d distortion_derivative(const camera::CameraIntrinsics& c, const Eigen::Vector2d& xy) {
  const double x = xy.x(), y = xy.y();
  const double k1 = c.distortion[0], k2 = c.distortion[1], p1 = c.distortion[2], p2 = c.distortion[3],
               k3 = c.distortion[4];
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double dradial_dr2 = k1 + r2 * (2 * k2 + 3 * k3 * r2);
  // xd = x radial + 2 p1 x y + p2 (r2 + 2 x^2),  yd = y radial + p1 (r2 + 2 y^2) + 2 p2 x y
  Eigen::Matrix2d d;
  d(0, 0) = radial + x * dradial_dr2 * 2 * x + 2 * p1 * y + 6 * p2 * x;
  d(0, 1) = x * dradial_dr2 * 2 * y + 2 * p1 * x + 2 * p2 * y;
  d(1, 0) = y * dradial_dr2 * 2 * x + 2 * p1 * x + 2 * p2 * y;
  d(1, 1) = radial + y * dradial_dr2 * 2 * y + 6 * p1 * y + 2 * p2 * x;
  d.row(0) *= c.fx_px;
  d.row(1) *= c.fy_px;
  return d;
}

}  // namespace naoloop::percepts
