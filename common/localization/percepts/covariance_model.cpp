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

Eigen::Matrix2d torso_part(const GroundCamera& camera, const GroundRay& g, double roll_variance,
                           double pitch_variance) {
  const Eigen::Matrix2d j = jacobian_torso_tilt(camera, g);
  return j * Eigen::Vector2d(roll_variance, pitch_variance).asDiagonal() * j.transpose();
}

Eigen::Matrix2d with_floor(Eigen::Matrix2d sigma, double min_stddev_m) {
  sigma.diagonal().array() += min_stddev_m * min_stddev_m;
  return sigma;
}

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

CalibrationAwareModel::CalibrationAwareModel(const CalibrationAwareParameters& parameters,
                                             const CalibrationUncertainty& calibration)
    : parameters_(parameters), calibration_(calibration) {
  check_stddev(parameters.pixel_stddev_px, "pixel_stddev_px");
  check_stddevs(parameters.tilt_estimate_stddev_rad, "tilt_estimate_stddev_rad");
  check_stddev(parameters.min_stddev_m, "min_stddev_m");
  check(parameters.uncalibrated, "uncalibrated");
  check(calibration, "calibration");
}

Eigen::Matrix2d CalibrationAwareModel::covariance(const GroundCamera& camera, kinematics::CameraId id,
                                                  const GroundRay& g, const Eigen::Vector2d& uv_px) const {
  const std::array<double, 3>& cam = calibration_.camera(id);
  const Eigen::Matrix<double, 2, 3> jc = jacobian_camera_rotation(camera, g);
  const Eigen::Vector3d cam_variance(cam[0] * cam[0], cam[1] * cam[1], cam[2] * cam[2]);
  const auto torso_variance = [&](int axis) {
    const double calibrated = calibration_.inertial_stddev_rad[axis];
    const double estimate = parameters_.tilt_estimate_stddev_rad[axis];
    return calibrated * calibrated + estimate * estimate;
  };
  const Eigen::Matrix2d sigma = pixel_part(camera, g, uv_px, parameters_.pixel_stddev_px) +
                                jc * cam_variance.asDiagonal() * jc.transpose() +
                                torso_part(camera, g, torso_variance(0), torso_variance(1));
  return with_floor(sigma, parameters_.min_stddev_m);
}

FixedCovarianceModel::FixedCovarianceModel(const FixedCovarianceParameters& parameters)
    : parameters_(parameters) {
  check_stddev(parameters.pixel_stddev_px, "pixel_stddev_px");
  check_stddevs(parameters.torso_rotation_stddev_rad, "torso_rotation_stddev_rad");
  check_stddev(parameters.min_stddev_m, "min_stddev_m");
}

Eigen::Matrix2d FixedCovarianceModel::covariance(const GroundCamera& camera, kinematics::CameraId /*id*/,
                                                 const GroundRay& g, const Eigen::Vector2d& uv_px) const {
  const double roll = parameters_.torso_rotation_stddev_rad[0];
  const double pitch = parameters_.torso_rotation_stddev_rad[1];
  const Eigen::Matrix2d sigma = pixel_part(camera, g, uv_px, parameters_.pixel_stddev_px) +
                                torso_part(camera, g, roll * roll, pitch * pitch);
  return with_floor(sigma, parameters_.min_stddev_m);
}

}  // namespace naoloop::percepts
