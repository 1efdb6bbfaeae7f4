// Closed-loop error of the second foot: both feet are fixed in the template, so the right sole's
// pose predicted through the left leg, the torso and the right leg must equal its known place.
//
//   T_pred = T_F_lsole * T_lsole_torso(theta_left) * T_torso_rsole(theta_right)
//   r[0..2] = (t_pred - t_F_rsole) / sigma_position                 (metres / metres)
//   r[3..5] = log(R_F_rsole^T * R_pred) / sigma_rotation            (angle-axis, rad / rad)
// This residual is what makes the right-leg offsets observable: without it the torso is built from
// the left leg alone and the right leg never enters the problem.
// Parameter block: the kNumParams calibration parameters (parameters.h), radians.
#pragma once

#include <ceres/rotation.h>

#include "calibration/core/cost_function_factory.h"
#include "calibration/core/measurement_model.h"

namespace naoloop::calibration {

struct ClosedLoopError {
  ClosedLoopError(const MeasurementModel& model, const SampleKinematics& joints, double sigma_position_m,
                  double sigma_rotation_rad)
      : model(&model),
        joints(joints),
        inverse_sigma_position(1.0 / sigma_position_m),
        inverse_sigma_rotation(1.0 / sigma_rotation_rad) {}

  template <typename T>
  bool operator()(const T* p, T* residual) const {
    const kinematics::Transform<T> predicted = model->right_sole_in_feet(p, joints);
    const kinematics::Transformd& known = model->feet().right_sole_in_feet;
    for (int i = 0; i < 3; ++i) {
      residual[i] = (predicted.translation(i) - T(known.translation(i))) * T(inverse_sigma_position);
    }
    const kinematics::Matrix3<T> delta = known.rotation.transpose().cast<T>() * predicted.rotation;
    T angle_axis[3];
    ceres::RotationMatrixToAngleAxis(delta.data(), angle_axis);  // Eigen is column major, as Ceres expects
    for (int i = 0; i < 3; ++i) residual[3 + i] = angle_axis[i] * T(inverse_sigma_rotation);
    return true;
  }

  static ceres::CostFunction* Create(DiffMode mode, double numeric_step, const MeasurementModel& model,
                                     const SampleKinematics& joints, double sigma_position_m,
                                     double sigma_rotation_rad) {
    return make_cost_function<ClosedLoopError, 6>(
        new ClosedLoopError(model, joints, sigma_position_m, sigma_rotation_rad), mode, numeric_step);
  }

  const MeasurementModel* model;
  SampleKinematics joints;
  double inverse_sigma_position;
  double inverse_sigma_rotation;
};

}  // namespace naoloop::calibration
