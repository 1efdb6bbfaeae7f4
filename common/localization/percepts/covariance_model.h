// The covariance of a percept's ground point, two ways behind one interface.
//
// CalibrationAwareModel: what the robot knows of its own uncertainty.
//   Sigma = J_pixel (s_px^2 I) J_pixel^T
//         + J_camera diag(s_cam_roll^2, s_cam_pitch^2, s_cam_yaw^2) J_camera^T
//         + J_torso diag(s_torso_roll^2, s_torso_pitch^2) J_torso^T
//   s_cam: the calibration's standard deviations of the camera used (CalibrationOffsets'
//   camera_top_stddev_rad / camera_bottom_stddev_rad, roll pitch yaw); s_torso^2 = the inertial
//   offsets' variance (inertial_stddev_rad, roll pitch) + the torso-tilt estimate's own variance while
//   walking (a parameter). A robot without offsets (never calibrated) uses `uncalibrated`: the
//   default standard deviations of an uncalibrated camera and inertial unit.
// FixedCovarianceModel: B-Human's legacy measurement covariance, a fixed deviation of the torso's
//   rotation whatever the calibration (0.02 rad roll, 0.06 rad pitch while walking), with the same
//   pixel noise: Sigma = J_pixel (s_px^2 I) J_pixel^T + J_torso diag(0.02^2, 0.06^2) J_torso^T.
// Jacobians: ground_jacobians.h. A floor `min_stddev_m` (each axis) keeps a near point's covariance
// from collapsing below what a detector can place. Both models say which part of the covariance is
// each percept's own (pixel noise, floor) and which comes from angles every percept of a frame
// shares (torso tilt, camera rotations), for a filter that weighs a frame's percepts jointly (the
// AMCL here does not yet: amcl_parameters.h, likelihood_exponent).
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>

#include "calibration/offsets/robot_offsets.h"
#include "localization/percepts/ground_jacobians.h"

namespace naoloop::percepts {

// What the calibration says of its own result (radians, one standard deviation).
struct CalibrationUncertainty {
  std::array<double, 3> camera_top_stddev_rad{};     // roll, pitch, yaw
  std::array<double, 3> camera_bottom_stddev_rad{};  // roll, pitch, yaw
  std::array<double, 2> inertial_stddev_rad{};       // torso roll, pitch
  const std::array<double, 3>& camera(kinematics::CameraId id) const {
    return id == kinematics::CameraId::kTop ? camera_top_stddev_rad : camera_bottom_stddev_rad;
  }
};

struct CalibrationAwareParameters {
  double pixel_stddev_px = 1.0;
  std::array<double, 2> tilt_estimate_stddev_rad{0.004, 0.006};  // torso roll, pitch while walking
  double min_stddev_m = 0.01;
  // A camera and inertial unit never calibrated: pitch errors of a few degrees are common (the head
  // pitch joint's zero and play, the torso's pitch; HULKs simulate joint errors of +-6.5 deg, and
  // B-Human's legacy model assumes 0.06 rad): 3 deg of pitch, 1 deg of roll and yaw per camera, 1 deg
  // of torso roll and pitch. (2 deg of roll and yaw made the pitch_error_1deg runs of
  // bench-localization worse: 2.3 cm RMSE against 1.9 cm, 3 seeds.)
  CalibrationUncertainty uncalibrated{{0.017, 0.052, 0.017}, {0.017, 0.052, 0.017}, {0.017, 0.017}};
};

struct FixedCovarianceParameters {
  double pixel_stddev_px = 1.0;
  std::array<double, 2> torso_rotation_stddev_rad{0.02, 0.06};  // roll, pitch while walking
  double min_stddev_m = 0.01;
};

// The uncertainty of a robot's offsets: theirs when it was calibrated (version > 0), else
// `uncalibrated`. Throws std::invalid_argument for a negative or non-finite standard deviation.
CalibrationUncertainty uncertainty_of(const offsets::RobotOffsets& offsets,
                                      const CalibrationUncertainty& uncalibrated);

// The angles whose errors every percept of a frame shares (radians): the torso's tilt (roll, pitch),
// then each camera's rotation (roll, pitch, yaw) for the top and the bottom camera. A frame's
// percepts are correlated through them: Sigma_ij = J_i diag(shared variance) J_j^T for i != j.
inline constexpr int kSharedAngles = 8;
using SharedAngles = Eigen::Matrix<double, kSharedAngles, 1>;
using SharedJacobian = Eigen::Matrix<double, 2, kSharedAngles>;
// d(ground point)/d(shared angles) of a percept of camera `id`: torso columns from
// jacobian_torso_tilt, that camera's columns from jacobian_camera_rotation, the other camera's zero.
SharedJacobian shared_jacobian(const GroundCamera& camera, kinematics::CameraId id, const GroundRay& g);

class GroundCovarianceModel {
 public:
  virtual ~GroundCovarianceModel() = default;
  virtual std::string name() const = 0;
  // The variances of the shared angles (rad^2).
  virtual SharedAngles shared_variance_rad2() const = 0;
  // Of those, the part that stays from frame to frame: the errors the calibration left (camera
  // rotations, the inertial unit's offset), which a filter may learn; the rest (the tilt estimate's
  // own error while walking) is new every frame.
  virtual SharedAngles persistent_variance_rad2() const = 0;
  // The part of the covariance no other percept shares: pixel noise and the floor (m^2, robot frame).
  virtual Eigen::Matrix2d independent_covariance(const GroundCamera& camera, const GroundRay& g,
                                                 const Eigen::Vector2d& uv_px) const = 0;
  // The 2x2 covariance (m^2, robot frame) of the ground point `g` of pixel `uv_px` of `camera`: the
  // independent part + J_shared diag(shared variance) J_shared^T.
  Eigen::Matrix2d covariance(const GroundCamera& camera, kinematics::CameraId id, const GroundRay& g,
                             const Eigen::Vector2d& uv_px) const;
};

class CalibrationAwareModel final : public GroundCovarianceModel {
 public:
  // Throws std::invalid_argument for a negative or non-finite parameter.
  CalibrationAwareModel(const CalibrationAwareParameters& parameters,
                        const CalibrationUncertainty& calibration);
  std::string name() const override { return "calibration_aware"; }
  SharedAngles shared_variance_rad2() const override;
  SharedAngles persistent_variance_rad2() const override;
  Eigen::Matrix2d independent_covariance(const GroundCamera& camera, const GroundRay& g,
                                         const Eigen::Vector2d& uv_px) const override;

 private:
  CalibrationAwareParameters parameters_;
  CalibrationUncertainty calibration_;
};

class FixedCovarianceModel final : public GroundCovarianceModel {
 public:
  explicit FixedCovarianceModel(const FixedCovarianceParameters& parameters);
  std::string name() const override { return "fixed"; }
  SharedAngles shared_variance_rad2() const override;
  // Zero: the fixed model's torso deviation is a deviation while walking, new every frame.
  SharedAngles persistent_variance_rad2() const override { return SharedAngles::Zero(); }
  Eigen::Matrix2d independent_covariance(const GroundCamera& camera, const GroundRay& g,
                                         const Eigen::Vector2d& uv_px) const override;

 private:
  FixedCovarianceParameters parameters_;
};

}  // namespace naoloop::percepts
