// The calibration's residual learned on the field: a robot never calibrated (3 deg of pitch prior)
// whose cameras are pitched 1 deg more than it believes finds that degree from the field at a known
// pose, and its corrected percepts sit nearer the truth; a robot whose calibration is right learns
// nothing spurious; nothing is learned at a pose the filter is unsure of, or with the fixed model (no prior).
#include "localization/amcl/shared_angle_estimator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "localization/percept_sim/camera_sim.h"
#include "localization/percepts/covariance_model.h"

namespace naoloop::amcl {
namespace {

constexpr double kDeg = field::kPi / 180;

struct Rig {
  field::FieldModel field{field::FieldDimensions{}};
  kinematics::NaoModel nao = kinematics::NaoModel::load_default();
  std::map<std::string, camera::CameraIntrinsics> cameras = camera::load_default_cameras();
  AssociationGrid grid{field};
  percept_sim::HiddenCameraErrors hidden;
  percepts::CalibrationAwareParameters aware;

  // Frames seen from `pose`, their percepts through `model`.
  std::vector<std::vector<percepts::Percept>> frames(const field::FieldPose& pose,
                                                     const percepts::GroundCovarianceModel& model,
                                                     int count) {
    percept_sim::CameraSimulator sim(field, nao, cameras, {}, hidden, 11);
    std::vector<std::vector<percepts::Percept>> out;
    for (int k = 0; k < count; ++k) {
      std::vector<percepts::Percept> frame;
      for (const auto& v : sim.views(pose, 0.1 * k)) {
        for (const auto& f : v.features) {
          if (auto p = percepts::percept_from_pixel(f, v.believed, v.id, model, 0.1)) frame.push_back(*p);
        }
      }
      out.push_back(frame);
    }
    return out;
  }
};

FrameAngleVariances variances_of(const percepts::GroundCovarianceModel& model) {
  return {model.persistent_variance_rad2(), model.shared_variance_rad2() - model.persistent_variance_rad2()};
}

const Eigen::Matrix3d kSurePose = Eigen::Vector3d(1e-4, 1e-4, 1e-4).asDiagonal();

// The mean distance of a frame's point percepts (in the field, at the true pose) from their features.
double point_error_m(const std::vector<percepts::Percept>& frame, const field::FieldPose& pose,
                     const AssociationGrid& grid) {
  double sum = 0.0;
  int n = 0;
  for (const auto& p : frame) {
    if (p.type == field::FeatureType::kLine) continue;
    const Eigen::Vector2d f = pose.to_field(p.position_m);
    sum += (f - grid.nearest_point(p.type, f).position_m).norm();
    ++n;
  }
  return n > 0 ? sum / n : 0.0;
}

TEST(SharedAngleEstimator, AnUncalibratedRobotLearnsItsCamerasPitchFromTheField) {
  Rig rig;
  rig.hidden.top_rpy_rad = {0.0, 1.0 * kDeg, 0.0};
  rig.hidden.bottom_rpy_rad = {0.0, 1.0 * kDeg, 0.0};
  const percepts::CalibrationAwareModel model(rig.aware, rig.aware.uncalibrated);
  const field::FieldPose pose{-2.0, 0.5, 0.3};
  const auto frames = rig.frames(pose, model, 150);
  SharedAngleEstimator estimator;
  estimator.set_prior(variances_of(model));
  ASSERT_TRUE(estimator.active());
  int learned = 0;
  for (const auto& frame : frames) learned += estimator.learn(frame, pose, kSurePose, rig.grid) > 0;
  EXPECT_GT(learned, 100);
  // The torso's pitch and the camera's pitch tilt the view alike: their sum is what the field shows
  // (believed minus true: -1 deg). The bottom camera sees no feature from here.
  const auto& e = estimator.mean_rad();
  EXPECT_NEAR(e[1] + e[3], -1.0 * kDeg, 0.25 * kDeg) << "top: torso " << e[1] << " camera " << e[3];
  EXPECT_LT(estimator.stddev_rad()[3], 2.0 * kDeg);  // from 3 deg
  // The learned angle taken out, the percepts sit nearer their features.
  const auto& last = frames.back();
  EXPECT_LT(point_error_m(estimator.corrected(last), pose, rig.grid),
            0.7 * point_error_m(last, pose, rig.grid));
}

TEST(SharedAngleEstimator, ARightCalibrationLearnsNothingSpurious) {
  Rig rig;  // no hidden error: the calibration's 0.09 deg of pitch is what is left
  percepts::CalibrationUncertainty calibrated{{0.001, 0.0015, 0.001}, {0.001, 0.0015, 0.001}, {0.001, 0.001}};
  const percepts::CalibrationAwareModel model(rig.aware, calibrated);
  const field::FieldPose pose{1.0, -1.0, 2.0};
  SharedAngleEstimator estimator;
  estimator.set_prior(variances_of(model));
  for (const auto& frame : rig.frames(pose, model, 30)) estimator.learn(frame, pose, kSurePose, rig.grid);
  EXPECT_LT(std::abs(estimator.mean_rad()[3]), 3 * 0.0015);
  EXPECT_LT(std::abs(estimator.mean_rad()[1]), 3 * std::hypot(0.001, 0.001));
}

TEST(SharedAngleEstimator, LearnsNothingAtAnUnsurePoseOrWithoutACalibrationPrior) {
  Rig rig;
  const percepts::CalibrationAwareModel aware(rig.aware, rig.aware.uncalibrated);
  const field::FieldPose pose{0.5, 0.5, -1.0};
  const auto frames = rig.frames(pose, aware, 3);
  SharedAngleEstimator estimator;
  estimator.set_prior(variances_of(aware));
  const Eigen::Matrix3d unsure = Eigen::Vector3d(0.09, 0.09, 0.01).asDiagonal();  // 0.3 m
  EXPECT_EQ(estimator.learn(frames[0], pose, unsure, rig.grid), 0);
  EXPECT_EQ(estimator.mean_rad(), percepts::SharedAngles::Zero());

  const percepts::FixedCovarianceModel fixed(percepts::FixedCovarianceParameters{});
  SharedAngleEstimator none;
  none.set_prior(variances_of(fixed));
  EXPECT_FALSE(none.active());
  EXPECT_EQ(none.learn(frames[0], pose, kSurePose, rig.grid), 0);
  const auto same = none.corrected(frames[0]);
  ASSERT_EQ(same.size(), frames[0].size());
  for (std::size_t i = 0; i < same.size(); ++i) EXPECT_EQ(same[i].position_m, frames[0][i].position_m);
}

}  // namespace
}  // namespace naoloop::amcl
