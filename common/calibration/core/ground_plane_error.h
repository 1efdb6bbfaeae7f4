// Ground-plane error of one marker corner, in metres: the MRL-SPL report's residual.
//
// The detected pixel is undistorted once (it does not depend on the parameters) to a ray direction
// d_c = (x, y, 1) in the optical frame. Through the model the ray becomes o + lambda * d in the
// feet frame, with o = t_F_optical and d = R_F_optical * d_c; it meets the ground z = 0 at
// lambda = -o_z / d_z. The residual is the horizontal distance to the corner's known place:
//   r = ((o + lambda d)_xy - P_F,xy) / sigma_ground              (2 residuals)
// A ray that does not point down (d_z >= 0) cannot be evaluated (returns false).
// Parameter block: the kNumParams calibration parameters (parameters.h), radians.
#pragma once

#include <Eigen/Core>

#include "calibration/core/cost_function_factory.h"
#include "calibration/core/measurement_model.h"

namespace naoloop::calibration {

struct GroundPlaneError {
  GroundPlaneError(const MeasurementModel& model, const SampleKinematics& joints,
                   const Eigen::Vector2d& ray_normalized, const Eigen::Vector3d& corner_in_feet_m,
                   double sigma_m)
      : model(&model),
        joints(joints),
        ray_normalized(ray_normalized),
        corner_in_feet_m(corner_in_feet_m),
        inverse_sigma(1.0 / sigma_m) {}

  template <typename T>
  bool operator()(const T* p, T* residual) const {
    return from_optical(model->optical_in_feet(p, joints), residual);
  }

  // The corner's part once the camera chain T_F_optical is known (cached_corner_cost.h).
  template <typename T>
  bool from_optical(const kinematics::Transform<T>& feet_optical, T* residual) const {
    const kinematics::Vector3<T> ray_optical(T(ray_normalized.x()), T(ray_normalized.y()), T(1));
    const kinematics::Vector3<T> d = feet_optical.rotation * ray_optical;
    const kinematics::Vector3<T>& o = feet_optical.translation;
    if (!(d.z() < T(0))) return false;
    const T lambda = -(o.z() - T(corner_in_feet_m.z())) / d.z();
    residual[0] = (o.x() + lambda * d.x() - T(corner_in_feet_m.x())) * T(inverse_sigma);
    residual[1] = (o.y() + lambda * d.y() - T(corner_in_feet_m.y())) * T(inverse_sigma);
    return true;
  }

  static ceres::CostFunction* Create(DiffMode mode, double numeric_step, const MeasurementModel& model,
                                     const SampleKinematics& joints, const Eigen::Vector2d& ray_normalized,
                                     const Eigen::Vector3d& corner_in_feet_m, double sigma_m) {
    return make_cost_function<GroundPlaneError, 2>(
        new GroundPlaneError(model, joints, ray_normalized, corner_in_feet_m, sigma_m), mode, numeric_step);
  }

  const MeasurementModel* model;
  SampleKinematics joints;
  Eigen::Vector2d ray_normalized;
  Eigen::Vector3d corner_in_feet_m;
  double inverse_sigma;
};

}  // namespace naoloop::calibration
