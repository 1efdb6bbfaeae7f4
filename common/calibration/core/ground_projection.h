// Ground projection of image points through the model, and the task-oriented accuracy figure:
// how far off the ground a point seen by a camera lands when the estimated calibration is used
// instead of the true one.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "calibration/core/measurement_model.h"
#include "calibration/core/settings.h"

namespace naoloop::calibration {

// Where the ray through pixel uv meets the ground z = 0 of the feet frame (metres), for measured
// joint angles and parameters p; nullopt when the ray does not point down.
std::optional<Eigen::Vector3d> pixel_to_ground(const MeasurementModel& model,
                                               const camera::CameraIntrinsics& intrinsics,
                                               const SampleKinematics& measured, const ParamVector& p,
                                               const Eigen::Vector2d& uv_px);

struct GroundErrorPoint {
  double distance_m = 0.0;      // ahead of the feet frame's origin
  double head_pitch_rad = 0.0;  // true head pitch used to look at the point
  double error_m = 0.0;         // |ground point through the estimate - true ground point|; NaN if lost
};

// The robot stands upright in the template (hip height 0.22 m) and pitches its head so that the
// camera looks at a ground point straight ahead at each distance (within the head's limits). The
// point's pixel is computed with the TRUE parameters, then projected back to the ground with the
// ESTIMATED ones; the error is the distance between the two ground points.
std::vector<GroundErrorPoint> ground_projection_errors(const CalibrationSetup& setup,
                                                       const kinematics::FeetPlacement& feet,
                                                       kinematics::CameraId camera, const ParamVector& truth,
                                                       const ParamVector& estimate,
                                                       const std::vector<double>& distances_m);

}  // namespace naoloop::calibration
