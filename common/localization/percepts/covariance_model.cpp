#include "localization/percepts/covariance_model.h"

#include <cmath>
#include <stdexcept>

namespace naoloop::percepts {
namespace {

void check_stddev(double value, const std::string& name) {
  if (!std::isfinite(value) || value < 0.0) {
    throw std::invalid_argument(name + " must be a finite standard deviation >= 0, got " +
                                std::to_string(value));
  }
}

template <std::size_t N>
void check_stddevs(const std::array<double, N>& values, const std::string& name) {
  for (std::size_t i = 0; i < N; ++i) check_stddev(values[i], name + "[" + std::to_string(i) + "]");
}

void check(const CalibrationUncertainty& u, const std::string& name) {
  check_stddevs(u.camera_top_stddev_rad, name + ".camera_top_stddev_rad");
  check_stddevs(u.camera_bottom_stddev_rad, name + ".camera_bottom_stddev_rad");
  check_stddevs(u.inertial_stddev_rad, name + ".inertial_stddev_rad");
}

Eigen::Matrix2d pixel_part(const GroundCamera& camera, const GroundRay& g, const Eigen::Vector2d& uv_px,
                           double pixel_stddev_px) {
  const Eigen::Matrix2d j = jacobian_pixel(camera, g, uv_px);
  return pixel_stddev_px * pixel_stddev_px * j * j.transpose();
}

double square(double x) { return x * x; }

}  // namespace

CalibrationUncertainty uncertainty_of(const offsets::RobotOffsets& offsets,
                                      const CalibrationUncertainty& uncalibrated) {
  if (offsets.version == 0) return uncalibrated;
  CalibrationUncertainty u;
  u.camera_top_stddev_rad = offsets.camera_top_stddev_rad;
  u.camera_bottom_stddev_rad = offsets.camera_bottom_stddev_rad;
  u.inertial_stddev_rad = offsets.inertial_stddev_rad;
  check(u, "offsets of " + offsets.robot_id);
  return u;
}

SharedJacobian shared_jacobian(const GroundCamera& camera, kinematics::CameraId id, const GroundRay& g) {
  SharedJacobian j = SharedJacobian::Zero();
  j.leftCols<2>() = jacobian_torso_tilt(camera, g);
  j.middleCols<3>(id == kinematics::CameraId::kTop ? 2 : 5) = jacobian_camera_rotation(camera, g);
  return j;
}

Eigen::Matrix2d GroundCovarianceModel::covariance(const GroundCamera& camera, kinematics::CameraId id,
                                                  const GroundRay& g, const Eigen::Vector2d& uv_px) const {
  const SharedJacobian j = shared_jacobian(camera, id, g);
  return independent_covariance(camera, g, uv_px) + j * shared_variance_rad2().asDiagonal() * j.transpose();
}

CalibrationAwareModel::CalibrationAwareModel(const CalibrationAwareParameters& parameters,
                                             const CalibrationUncertainty& calibration)
    : parameters_(parameters), calibration_(calibration) {
  check_stddev(parameters.pixel_stddev_px, "pixel_stddev_px");
  check_stddevs(parameters.tilt_estimate_stddev_rad, "tilt_estimate_stddev_rad");
  check_stddev(parameters.min_stddev_m, "min_stddev_m");
  check(parameters.uncalibrated, "uncalibrated");
  check(calibration, "calibration");
}

SharedAngles CalibrationAwareModel::shared_variance_rad2() const {
  SharedAngles v;
  for (int axis = 0; axis < 2; ++axis) {
    v[axis] =
        square(calibration_.inertial_stddev_rad[axis]) + square(parameters_.tilt_estimate_stddev_rad[axis]);
  }
  for (int k = 0; k < 3; ++k) {
    v[2 + k] = square(calibration_.camera_top_stddev_rad[k]);
    v[5 + k] = square(calibration_.camera_bottom_stddev_rad[k]);
  }
  return v;
}

SharedAngles CalibrationAwareModel::persistent_variance_rad2() const {
  SharedAngles v;
  for (int axis = 0; axis < 2; ++axis) v[axis] = square(calibration_.inertial_stddev_rad[axis]);
  for (int k = 0; k < 3; ++k) {
    v[2 + k] = square(calibration_.camera_top_stddev_rad[k]);
    v[5 + k] = square(calibration_.camera_bottom_stddev_rad[k]);
  }
  return v;
}

Eigen::Matrix2d CalibrationAwareModel::independent_covariance(const GroundCamera& camera, const GroundRay& g,
                                                              const Eigen::Vector2d& uv_px) const {
  return pixel_part(camera, g, uv_px, parameters_.pixel_stddev_px) +
         square(parameters_.min_stddev_m) * Eigen::Matrix2d::Identity();
}

FixedCovarianceModel::FixedCovarianceModel(const FixedCovarianceParameters& parameters)
    : parameters_(parameters) {
  check_stddev(parameters.pixel_stddev_px, "pixel_stddev_px");
  check_stddevs(parameters.torso_rotation_stddev_rad, "torso_rotation_stddev_rad");
  check_stddev(parameters.min_stddev_m, "min_stddev_m");
}

SharedAngles FixedCovarianceModel::shared_variance_rad2() const {
  SharedAngles v = SharedAngles::Zero();
  v[0] = square(parameters_.torso_rotation_stddev_rad[0]);
  v[1] = square(parameters_.torso_rotation_stddev_rad[1]);
  return v;
}

Eigen::Matrix2d FixedCovarianceModel::independent_covariance(const GroundCamera& camera, const GroundRay& g,
                                                             const Eigen::Vector2d& uv_px) const {
  return pixel_part(camera, g, uv_px, parameters_.pixel_stddev_px) +
         square(parameters_.min_stddev_m) * Eigen::Matrix2d::Identity();
}

}  // namespace naoloop::percepts
