#include "calibration/core/ground_projection.h"

#include <algorithm>
#include <cmath>

#include "platform/kinematics/stance_ik.h"

namespace naoloop::calibration {

std::optional<Eigen::Vector3d> pixel_to_ground(const MeasurementModel& model,
                                               const camera::CameraIntrinsics& intrinsics,
                                               const SampleKinematics& measured, const ParamVector& p,
                                               const Eigen::Vector2d& uv_px) {
  const Eigen::Vector2d xy = intrinsics.undistort_to_normalized(uv_px);
  const kinematics::Transformd feet_optical = model.optical_in_feet(p.data(), measured);
  const Eigen::Vector3d d = feet_optical.rotation * Eigen::Vector3d(xy.x(), xy.y(), 1.0);
  const Eigen::Vector3d& o = feet_optical.translation;
  if (!(d.z() < 0)) return std::nullopt;
  return Eigen::Vector3d(o + (-o.z() / d.z()) * d);
}

std::vector<GroundErrorPoint> ground_projection_errors(const CalibrationSetup& setup,
                                                       const kinematics::FeetPlacement& feet,
                                                       kinematics::CameraId camera, const ParamVector& truth,
                                                       const ParamVector& estimate,
                                                       const std::vector<double>& distances_m) {
  const MeasurementModel model(setup.model, feet);
  const camera::CameraIntrinsics& intrinsics = setup.cameras.at(kinematics::camera_name(camera));
  const auto pitch_limits = setup.model.limits_rad("HeadPitch");
  std::vector<GroundErrorPoint> out;
  for (double distance : distances_m) {
    kinematics::StancePose pose;
    pose.hip_height_m = 0.22;
    // Aim: two passes of "pitch the head by the angle between the optical axis and the point".
    for (int pass = 0; pass < 2; ++pass) {
      const kinematics::StanceSolution s =
          kinematics::solve_stance(setup.model, feet, pose, truth[kRHipYawPitchDelta]);
      SampleKinematics k;
      k.camera = camera;
      k.left_rad = s.left_leg_rad;
      k.right_rad = s.right_leg_rad;
      k.head_rad = s.head_rad;
      const ParamVector zero{};
      const kinematics::Transformd cam = model.optical_in_feet(zero.data(), k);
      const Eigen::Vector3d to_point = Eigen::Vector3d(distance, 0, 0) - cam.translation;
      const Eigen::Vector3d axis = cam.rotation.col(2);
      const double point_down = std::atan2(-to_point.z(), std::hypot(to_point.x(), to_point.y()));
      const double axis_down = std::atan2(-axis.z(), std::hypot(axis.x(), axis.y()));
      pose.head_pitch_rad =
          std::clamp(pose.head_pitch_rad + point_down - axis_down, pitch_limits[0], pitch_limits[1]);
    }
    const kinematics::StanceSolution s =
        kinematics::solve_stance(setup.model, feet, pose, truth[kRHipYawPitchDelta]);
    // Measured angles of that stance: q = theta - dq_true.
    SampleKinematics measured;
    measured.camera = camera;
    measured.left_rad[0] = s.left_leg_rad[0] - truth[kHipYawPitch];
    for (int i = 1; i < 6; ++i) {
      measured.left_rad[i] = s.left_leg_rad[i] - truth[kLHipRoll + i - 1];
      measured.right_rad[i] = s.right_leg_rad[i] - truth[kRHipRoll + i - 1];
    }
    measured.right_rad[0] = measured.left_rad[0];
    measured.head_rad = {s.head_rad[0] - truth[kHeadYaw], s.head_rad[1] - truth[kHeadPitch]};

    GroundErrorPoint point;
    point.distance_m = distance;
    point.head_pitch_rad = pose.head_pitch_rad;
    point.error_m = std::nan("");
    const Eigen::Vector3d ground(distance, 0.0, 0.0);
    const Eigen::Vector3d in_camera = model.optical_in_feet(truth.data(), measured).inverse() * ground;
    Eigen::Vector2d uv;
    if (intrinsics.project(in_camera.data(), uv.data())) {
      try {
        const auto seen = pixel_to_ground(model, intrinsics, measured, estimate, uv);
        if (seen) point.error_m = (*seen - ground).norm();
      } catch (const std::invalid_argument&) {
      }
    }
    out.push_back(point);
  }
  return out;
}

}  // namespace naoloop::calibration
