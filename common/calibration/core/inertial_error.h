// Inertial error: the torso roll and pitch the inertial unit measured against the orientation of
// the torso given by the support-leg chain (the template is level, so the feet frame's z is up).
//
//   (roll, pitch)_pred = roll_pitch_from_up(R_F_torso(theta_left))      (kinematics/rigid_transform.h)
//   r = ((roll, pitch)_pred + (dImuRoll, dImuPitch) - (roll, pitch)_measured) / sigma   (2 residuals)
// Parameter block: the kNumParams calibration parameters (parameters.h), radians.
#pragma once

#include "calibration/core/cost_function_factory.h"
#include "calibration/core/measurement_model.h"

namespace naoloop::calibration {

struct InertialError {
  InertialError(const MeasurementModel& model, const SampleKinematics& joints, double roll_rad,
                double pitch_rad, double sigma_rad)
      : model(&model),
        joints(joints),
        measured_roll_rad(roll_rad),
        measured_pitch_rad(pitch_rad),
        inverse_sigma(1.0 / sigma_rad) {}

  template <typename T>
  bool operator()(const T* p, T* residual) const {
    const kinematics::Transform<T> torso = model->torso_in_feet(p, joints);
    const Eigen::Matrix<T, 2, 1> rp = kinematics::roll_pitch_from_up(torso.rotation);
    residual[0] = (rp(0) + p[kImuRoll] - T(measured_roll_rad)) * T(inverse_sigma);
    residual[1] = (rp(1) + p[kImuPitch] - T(measured_pitch_rad)) * T(inverse_sigma);
    return true;
  }

  static ceres::CostFunction* Create(DiffMode mode, double numeric_step, const MeasurementModel& model,
                                     const SampleKinematics& joints, double roll_rad, double pitch_rad,
                                     double sigma_rad) {
    return make_cost_function<InertialError, 2>(
        new InertialError(model, joints, roll_rad, pitch_rad, sigma_rad), mode, numeric_step);
  }

  const MeasurementModel* model;
  SampleKinematics joints;
  double measured_roll_rad;
  double measured_pitch_rad;
  double inverse_sigma;
};

}  // namespace naoloop::calibration
