#include "calibration/core/task_accuracy.h"

#include <ceres/jet.h>

#include <cmath>

#include "calibration/core/ground_projection.h"
#include "calibration/core/measurement_model.h"
#include "platform/kinematics/stance_ik.h"

namespace naoloop::calibration {
namespace {

using Jet = ceres::Jet<double, kNumParams>;

constexpr double kWorkingHipHeightM = 0.22;  // as ground_projection_errors

// Measured joint angles of the working stance with the head pitched by head_pitch_rad (true angles
// from the IK, measured = true - offset).
SampleKinematics working_stance(const CalibrationSetup& setup, const kinematics::FeetPlacement& feet,
                                kinematics::CameraId camera, const ParamVector& truth,
                                double head_pitch_rad) {
  kinematics::StancePose pose;
  pose.hip_height_m = kWorkingHipHeightM;
  pose.head_pitch_rad = head_pitch_rad;
  const kinematics::StanceSolution s =
      kinematics::solve_stance(setup.model, feet, pose, truth[kRHipYawPitchDelta]);
  SampleKinematics k;
  k.camera = camera;
  k.left_rad[0] = s.left_leg_rad[0] - truth[kHipYawPitch];
  for (int i = 1; i < 6; ++i) {
    k.left_rad[i] = s.left_leg_rad[i] - truth[kLHipRoll + i - 1];
    k.right_rad[i] = s.right_leg_rad[i] - truth[kRHipRoll + i - 1];
  }
  k.right_rad[0] = k.left_rad[0];
  k.head_rad = {s.head_rad[0] - truth[kHeadYaw], s.head_rad[1] - truth[kHeadPitch]};
  return k;
}

std::array<Jet, kNumParams> jets_at(const ParamVector& x) {
  std::array<Jet, kNumParams> p;
  for (int i = 0; i < kNumParams; ++i) p[i] = Jet(x[i], i);
  return p;
}

ParamRow2 derivatives(const Jet& a, const Jet& b) {
  ParamRow2 out;
  out.row(0) = a.v.transpose();
  out.row(1) = b.v.transpose();
  return out;
}

}  // namespace

TaskSensitivity task_sensitivity(const CalibrationSetup& setup, const kinematics::FeetPlacement& feet,
                                 kinematics::CameraId camera, const ParamVector& truth,
                                 const std::vector<double>& distances_m) {
  const MeasurementModel model(setup.model, feet);
  // The head pitch looking at each point, as the ground error figure uses it.
  const std::vector<GroundErrorPoint> aims =
      ground_projection_errors(setup, feet, camera, truth, truth, distances_m);
  const std::array<Jet, kNumParams> p = jets_at(truth);
  TaskSensitivity out;
  out.distances_m = distances_m;
  for (std::size_t i = 0; i < distances_m.size(); ++i) {
    const SampleKinematics k = working_stance(setup, feet, camera, truth, aims[i].head_pitch_rad);
    // The pixel's normalised ray through the true model (undistort(distort(x)) = x).
    const Eigen::Vector3d point(distances_m[i], 0.0, 0.0);
    const Eigen::Vector3d in_optical = model.optical_in_feet(truth.data(), k).inverse() * point;
    const Eigen::Vector2d xy = in_optical.head<2>() / in_optical.z();
    const kinematics::Transform<Jet> optical = model.optical_in_feet(p.data(), k);
    const kinematics::Vector3<Jet> d =
        optical.rotation * kinematics::Vector3<Jet>(Jet(xy.x()), Jet(xy.y()), Jet(1.0));
    const kinematics::Vector3<Jet>& o = optical.translation;
    const Jet scale = -o.z() / d.z();
    out.head_pitch_rad.push_back(aims[i].head_pitch_rad);
    out.ground.push_back(derivatives(o.x() + scale * d.x(), o.y() + scale * d.y()));
  }
  const SampleKinematics k = working_stance(setup, feet, camera, truth, 0.0);
  const kinematics::Transform<Jet> torso = model.torso_in_feet(p.data(), k);
  const Eigen::Matrix<Jet, 2, 1> rp = kinematics::roll_pitch_from_up(torso.rotation);
  out.torso = derivatives(rp(0), rp(1));
  return out;
}

TaskFigures task_bounds(const TaskSensitivity& sensitivity, const Eigen::MatrixXd& covariance,
                        const std::vector<int>& params) {
  const auto n = static_cast<Eigen::Index>(params.size());
  auto restrict = [&](const ParamRow2& g) {
    Eigen::Matrix<double, 2, Eigen::Dynamic> out(2, n);
    for (Eigen::Index k = 0; k < n; ++k) out.col(k) = g.col(params[static_cast<std::size_t>(k)]);
    return out;
  };
  TaskFigures f;
  for (const ParamRow2& g : sensitivity.ground) {
    const auto gs = restrict(g);
    f.ground_m.push_back(std::sqrt((gs * covariance * gs.transpose()).trace()));
  }
  const auto ts = restrict(sensitivity.torso);
  const Eigen::Matrix2d torso = ts * covariance * ts.transpose();
  f.torso_roll_rad = std::sqrt(torso(0, 0));
  f.torso_pitch_rad = std::sqrt(torso(1, 1));
  return f;
}

TaskFigures task_errors(const CalibrationSetup& setup, const kinematics::FeetPlacement& feet,
                        kinematics::CameraId camera, const ParamVector& truth, const ParamVector& estimate,
                        const std::vector<double>& distances_m) {
  TaskFigures f;
  for (const auto& g : ground_projection_errors(setup, feet, camera, truth, estimate, distances_m)) {
    f.ground_m.push_back(g.error_m);
  }
  const MeasurementModel model(setup.model, feet);
  const SampleKinematics k = working_stance(setup, feet, camera, truth, 0.0);
  const Eigen::Vector2d est =
      kinematics::roll_pitch_from_up(model.torso_in_feet(estimate.data(), k).rotation);
  const Eigen::Vector2d tru = kinematics::roll_pitch_from_up(model.torso_in_feet(truth.data(), k).rotation);
  f.torso_roll_rad = est(0) - tru(0);
  f.torso_pitch_rad = est(1) - tru(1);
  return f;
}

}  // namespace naoloop::calibration
