// The covariance models: far features weigh less, a calibrated camera's percepts are tighter than an
// uncalibrated one's, the fixed model ignores the calibration, and the covariance is what the
// propagated errors actually scatter (Monte Carlo through the projection).
#include "localization/percepts/covariance_model.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>
#include <stdexcept>

#include "localization/percepts/percept.h"
#include "percepts_test_helpers.h"

namespace naoloop::percepts {
namespace {

using kinematics::CameraId;

CalibrationUncertainty calibrated() { return {{0.001, 0.002, 0.001}, {0.001, 0.002, 0.001}, {0.001, 0.001}}; }

// Covariance of the ground point on the image's middle column at row v.
Eigen::Matrix2d covariance_at(const GroundCovarianceModel& model, double v,
                              Eigen::Vector2d* ground = nullptr) {
  const GroundCamera cam = testing::camera_in_stance(CameraId::kTop, {0.0, 0.0});
  const auto g = ground_ray(cam, {320.0, v});
  EXPECT_TRUE(g.has_value());
  if (ground != nullptr) *ground = g->ground.head<2>();
  return model.covariance(cam, CameraId::kTop, *g, {320.0, v});
}

TEST(CovarianceModel, FarFeaturesWeighLess) {
  const CalibrationAwareModel aware({}, calibrated());
  const FixedCovarianceModel fixed({});
  for (const GroundCovarianceModel* model : {static_cast<const GroundCovarianceModel*>(&aware),
                                             static_cast<const GroundCovarianceModel*>(&fixed)}) {
    double previous_det = 0.0;
    double previous_distance = 1e9;
    for (const double v : {470.0, 400.0, 330.0, 280.0, 260.0}) {  // from near to far
      Eigen::Vector2d p;
      const Eigen::Matrix2d s = covariance_at(*model, v, &p);
      EXPECT_GT(s.determinant(), previous_det) << model->name() << " at " << p.transpose();
      EXPECT_GT(p.norm(), previous_distance == 1e9 ? 0.0 : previous_distance);
      previous_det = s.determinant();
      previous_distance = p.norm();
    }
  }
}

TEST(CovarianceModel, AnUncalibratedCameraIsLessCertainThanACalibratedOne) {
  const CalibrationAwareParameters parameters;
  const CalibrationAwareModel calibrated_model(parameters, calibrated());
  offsets::RobotOffsets never_calibrated;  // version 0
  const CalibrationAwareModel uncalibrated_model(parameters,
                                                 uncertainty_of(never_calibrated, parameters.uncalibrated));
  const Eigen::Matrix2d a = covariance_at(calibrated_model, 280.0);
  const Eigen::Matrix2d b = covariance_at(uncalibrated_model, 280.0);
  EXPECT_GT(b(0, 0), 4 * a(0, 0));
}

TEST(CovarianceModel, ACalibratedRobotsOwnStandardDeviationsAreUsed) {
  offsets::RobotOffsets o;
  o.robot_id = "nao1";
  o.version = 3;
  o.camera_top_stddev_rad = {0.001, 0.0025, 0.001};
  const CalibrationUncertainty u = uncertainty_of(o, CalibrationAwareParameters{}.uncalibrated);
  EXPECT_DOUBLE_EQ(u.camera_top_stddev_rad[1], 0.0025);
  o.camera_top_stddev_rad[1] = -1.0;
  EXPECT_THROW(uncertainty_of(o, CalibrationAwareParameters{}.uncalibrated), std::invalid_argument);
  CalibrationAwareParameters bad;
  bad.pixel_stddev_px = std::nan("");
  EXPECT_THROW(CalibrationAwareModel(bad, calibrated()), std::invalid_argument);
}

TEST(CovarianceModel, TheFixedModelAssumesTheSameTorsoDeviationWhateverTheCalibration) {
  const FixedCovarianceModel fixed({});
  const CalibrationAwareModel aware({}, calibrated());
  // B-Human's 0.06 rad of pitch is far more than a calibrated robot's: its far percepts are loose.
  EXPECT_GT(covariance_at(fixed, 280.0)(0, 0), 10 * covariance_at(aware, 280.0)(0, 0));
}

TEST(CovarianceModel, TheCovarianceIsTheScatterOfThePropagatedErrors) {
  CalibrationAwareParameters parameters;
  parameters.min_stddev_m = 0.0;
  parameters.tilt_estimate_stddev_rad = {0.004, 0.006};
  const CalibrationUncertainty u{{0.003, 0.004, 0.002}, {0.003, 0.004, 0.002}, {0.002, 0.003}};
  const CalibrationAwareModel model(parameters, u);
  const std::array<double, 2> head{0.3, 0.05};
  const GroundCamera nominal = testing::camera_in_stance(CameraId::kTop, head);
  const Eigen::Vector2d uv(250.0, 330.0);
  const auto g = ground_ray(nominal, uv);
  ASSERT_TRUE(g.has_value());
  const Eigen::Matrix2d predicted = model.covariance(nominal, CameraId::kTop, *g, uv);

  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  const int samples = 3000;
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (int i = 0; i < samples; ++i) {
    const std::array<double, 3> correction{u.camera_top_stddev_rad[0] * n(rng),
                                           u.camera_top_stddev_rad[1] * n(rng),
                                           u.camera_top_stddev_rad[2] * n(rng)};
    const double roll_sd = std::hypot(u.inertial_stddev_rad[0], parameters.tilt_estimate_stddev_rad[0]);
    const double pitch_sd = std::hypot(u.inertial_stddev_rad[1], parameters.tilt_estimate_stddev_rad[1]);
    const std::array<double, 2> tilt{roll_sd * n(rng), pitch_sd * n(rng)};
    const Eigen::Vector2d pixel = uv + parameters.pixel_stddev_px * Eigen::Vector2d(n(rng), n(rng));
    const auto p = testing::camera_in_stance(CameraId::kTop, head, correction, tilt).ground_of_pixel(pixel);
    ASSERT_TRUE(p.has_value());
    const Eigen::Vector2d e = *p - g->ground.head<2>();
    scatter += e * e.transpose() / samples;
  }
  EXPECT_NEAR(scatter(0, 0), predicted(0, 0), 0.12 * predicted(0, 0));
  EXPECT_NEAR(scatter(1, 1), predicted(1, 1), 0.12 * predicted(1, 1));
}

TEST(Percept, APixelFeatureBecomesAGroundPointWithItsOrientation) {
  const GroundCamera cam = testing::camera_in_stance(CameraId::kTop, {0.0, 0.0});
  const CalibrationAwareModel model({}, calibrated());
  const Eigen::Vector2d corner(2.0, 0.3), along(2.0, 0.6);  // orientation +y
  PixelFeature f;
  f.type = field::FeatureType::kLCorner;
  f.uv_px = *cam.pixel_of_ground(corner);
  f.direction_uv_px = *cam.pixel_of_ground(along);
  const auto p = percept_from_pixel(f, cam, CameraId::kTop, model, 0.1);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR((p->position_m - corner).norm(), 0.0, 1e-7);
  EXPECT_NEAR(p->orientation_rad, 3.14159265358979 / 2, 1e-6);
  EXPECT_DOUBLE_EQ(p->orientation_stddev_rad, 0.1);
  EXPECT_GT(p->covariance_m2.determinant(), 0.0);
}

TEST(CovarianceModel, TheIndependentAndSharedPartsMakeTheCovariance) {
  const GroundCamera cam = testing::camera_in_stance(CameraId::kBottom, {0.2, 0.0});
  const auto g = ground_ray(cam, {400.0, 300.0});
  ASSERT_TRUE(g.has_value());
  const CalibrationAwareModel aware({}, calibrated());
  const FixedCovarianceModel fixed({});
  for (const GroundCovarianceModel* m : {static_cast<const GroundCovarianceModel*>(&aware),
                                         static_cast<const GroundCovarianceModel*>(&fixed)}) {
    const SharedJacobian j = shared_jacobian(cam, CameraId::kBottom, *g);
    EXPECT_TRUE(j.middleCols<3>(2).isZero()) << "the top camera's angles do not move a bottom camera percept";
    const Eigen::Matrix2d sum = m->independent_covariance(cam, *g, {400.0, 300.0}) +
                                j * m->shared_variance_rad2().asDiagonal() * j.transpose();
    EXPECT_NEAR((sum - m->covariance(cam, CameraId::kBottom, *g, {400.0, 300.0})).norm(), 0.0, 1e-15);
  }
  EXPECT_DOUBLE_EQ(fixed.shared_variance_rad2()[1], 0.06 * 0.06);
  EXPECT_DOUBLE_EQ(fixed.shared_variance_rad2()[3], 0.0);
}

}  // namespace
}  // namespace naoloop::percepts
