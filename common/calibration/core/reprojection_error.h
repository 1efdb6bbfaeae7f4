// Image reprojection error of one marker corner, in pixels.
//
// The corner's known place P_F in the feet frame is brought into the camera's optical frame through
// the support-leg chain and the head, P_c = T_F_optical(p)^-1 * P_F, and projected with the
// camera's pinhole + distortion model; the residual is the difference to the detected pixel,
// divided by the detection standard deviation:
//   r = (pi(P_c) - uv_detected) / sigma_px                      (2 residuals)
// Parameter block: the kNumParams calibration parameters (parameters.h), radians.
#pragma once

#include <Eigen/Core>

#include "calibration/camera/pinhole_camera.h"
#include "calibration/core/cost_function_factory.h"
#include "calibration/core/measurement_model.h"

namespace naoloop::calibration {

struct ReprojectionError {
  ReprojectionError(const MeasurementModel& model, const SampleKinematics& joints,
                    const camera::CameraIntrinsics& intrinsics, const Eigen::Vector3d& corner_in_feet_m,
                    const Eigen::Vector2d& detected_px, double sigma_px)
      : model(&model),
        joints(joints),
        intrinsics(intrinsics),
        corner_in_feet_m(corner_in_feet_m),
        detected_px(detected_px),
        inverse_sigma(1.0 / sigma_px) {}

  template <typename T>
  bool operator()(const T* p, T* residual) const {
    return from_optical(model->optical_in_feet(p, joints), residual);
  }

  // The corner's part once the camera chain T_F_optical is known (cached_corner_cost.h).
  template <typename T>
  bool from_optical(const kinematics::Transform<T>& feet_optical, T* residual) const {
    const kinematics::Vector3<T> corner_optical = feet_optical.inverse() * corner_in_feet_m.cast<T>();
    T uv[2];
    if (!intrinsics.project(corner_optical.data(), uv)) return false;  // corner behind the camera
    residual[0] = (uv[0] - T(detected_px.x())) * T(inverse_sigma);
    residual[1] = (uv[1] - T(detected_px.y())) * T(inverse_sigma);
    return true;
  }

  static ceres::CostFunction* Create(DiffMode mode, double numeric_step, const MeasurementModel& model,
                                     const SampleKinematics& joints,
                                     const camera::CameraIntrinsics& intrinsics,
                                     const Eigen::Vector3d& corner_in_feet_m,
                                     const Eigen::Vector2d& detected_px, double sigma_px) {
    return make_cost_function<ReprojectionError, 2>(
        new ReprojectionError(model, joints, intrinsics, corner_in_feet_m, detected_px, sigma_px), mode,
        numeric_step);
  }

  const MeasurementModel* model;
  SampleKinematics joints;
  camera::CameraIntrinsics intrinsics;
  Eigen::Vector3d corner_in_feet_m;
  Eigen::Vector2d detected_px;
  double inverse_sigma;
};

}  // namespace naoloop::calibration
