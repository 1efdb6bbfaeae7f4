// Task-oriented accuracy (the criterion of Carrillo et al. 2013): what a user of the calibration
// needs is where a pixel lands on the ground and how the torso is oriented in the WORKING stance,
// not each offset by itself.
//
// Working stance (as calibration/ground_projection.h): upright in the template, hip height 0.22 m,
// head yaw 0, head pitched so that the camera's optical axis meets a ground point straight ahead at
// each distance. For true parameters theta* the point's pixel is computed through the true model;
// with the estimate theta the same pixel is projected back to the ground, and the torso's roll and
// pitch are computed through the estimated leg chain:
//   ground(theta)  = o + (-o_z / d_z) d,   o, d: camera centre and ray of the pixel in the feet frame
//   torso(theta)   = roll_pitch_from_up(R_F_torso(theta))
// The sensitivities G = d ground / d theta (m/rad, x and y) and d torso / d theta (rad/rad) at the
// truth are exact (ceres::Jet). For an estimate with covariance C the RMS error bound is
// sqrt(trace(G C G^T)) on the ground and sqrt((G C G^T)_kk) for the torso's roll and pitch.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "calibration/core/settings.h"
#include "platform/kinematics/nao_model.h"

namespace naoloop::calibration {

using ParamRow2 = Eigen::Matrix<double, 2, kNumParams>;

struct TaskSensitivity {
  std::vector<double> distances_m;
  std::vector<double> head_pitch_rad;  // true head pitch looking at each point
  std::vector<ParamRow2> ground;       // per distance: d(ground x, y) / d(parameters), m/rad
  ParamRow2 torso;                     // d(torso roll, pitch) / d(parameters), rad/rad
};

// Sensitivities of the working stance for the camera at the truth `truth_rad`.
TaskSensitivity task_sensitivity(const CalibrationSetup& setup, const kinematics::FeetPlacement& feet,
                                 kinematics::CameraId camera, const ParamVector& truth_rad,
                                 const std::vector<double>& distances_m);

struct TaskFigures {
  std::vector<double> ground_m;  // per distance
  double torso_roll_rad = 0.0;
  double torso_pitch_rad = 0.0;
};

// RMS bounds for an estimate of the parameters `params` (columns of `covariance_rad2`, others exact).
TaskFigures task_bounds(const TaskSensitivity& sensitivity, const Eigen::MatrixXd& covariance_rad2,
                        const std::vector<int>& params);

// The actual errors of an estimate (ground: ground_projection_errors; torso: signed,
// estimate minus truth).
TaskFigures task_errors(const CalibrationSetup& setup, const kinematics::FeetPlacement& feet,
                        kinematics::CameraId camera, const ParamVector& truth_rad,
                        const ParamVector& estimate_rad, const std::vector<double>& distances_m);

}  // namespace naoloop::calibration
