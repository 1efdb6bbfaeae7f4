// Residual functors: exact and numeric Jacobians agree; residuals vanish at the truth; the closed
// loop is what makes the right leg observable.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <memory>
#include <random>

#include "calibration/core/closed_loop_error.h"
#include "calibration/core/corner_cost_factory.h"
#include "calibration/core/ground_plane_error.h"
#include "calibration/core/inertial_error.h"
#include "calibration/core/reprojection_error.h"
#include "test_support.h"

namespace naoloop::calibration {
namespace {

using testing::default_setup;
using testing::kDeg;

// Relative agreement of the Jacobians of two cost functions at x.
double jacobian_mismatch(ceres::CostFunction* a_raw, ceres::CostFunction* b_raw, const ParamVector& x) {
  std::unique_ptr<ceres::CostFunction> a(a_raw), b(b_raw);
  const int m = a->num_residuals();
  std::vector<double> ra(m), rb(m), ja(m * kNumParams), jb(m * kNumParams);
  const double* params[] = {x.data()};
  double* jac_a[] = {ja.data()};
  double* jac_b[] = {jb.data()};
  EXPECT_TRUE(a->Evaluate(params, ra.data(), jac_a));
  EXPECT_TRUE(b->Evaluate(params, rb.data(), jac_b));
  double scale = 0, diff = 0;
  for (int i = 0; i < m * kNumParams; ++i) {
    scale = std::max(scale, std::abs(ja[i]));
    diff = std::max(diff, std::abs(ja[i] - jb[i]));
  }
  for (int i = 0; i < m; ++i) EXPECT_NEAR(ra[i], rb[i], 1e-12 * (1 + std::abs(ra[i])));
  return diff / scale;
}

class ResidualTest : public ::testing::Test {
 protected:
  void SetUp() override {
    hidden = random_offsets(settings.enabled, 4 * kDeg, 11);
    samples = testing::synthetic(hidden);
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> u(-3 * kDeg, 3 * kDeg);
    for (int i = 0; i < kNumParams; ++i) x[i] = hidden[i] + u(rng);  // away from the solution
  }
  CalibrationSettings settings = CalibrationSettings::defaults();
  ParamVector hidden{}, x{};
  SampleSet samples;
  const MeasurementModel model{default_setup().model, settings.feet};
};

TEST_F(ResidualTest, AutomaticAndNumericJacobiansAgree) {
  for (int s : {0, 7, 14}) {
    const CalibrationSample& sample = samples.samples[s];
    const SampleKinematics k = sample_kinematics(sample, "test");
    SampleKinematics kc = k;
    kc.camera = kinematics::camera_from_name(sample.camera);
    const camera::CameraIntrinsics& intr = default_setup().cameras.at(sample.camera);
    const CornerObservation& c = sample.corners.front();
    const Eigen::Vector3d corner = default_setup().board.corner_in_feet(c.id);
    auto make_reprojection = [&](DiffMode mode) {
      return ReprojectionError::Create(mode, 1e-6, model, kc, intr, corner, c.uv_px, 0.5);
    };
    EXPECT_LT(jacobian_mismatch(make_reprojection(DiffMode::kAutomatic),
                                make_reprojection(DiffMode::kNumericCentral), x),
              1e-6);
    const Eigen::Vector2d ray = intr.undistort_to_normalized(c.uv_px);
    auto make_ground = [&](DiffMode mode) {
      return GroundPlaneError::Create(mode, 1e-6, model, kc, ray, corner, 0.005);
    };
    EXPECT_LT(jacobian_mismatch(make_ground(DiffMode::kAutomatic), make_ground(DiffMode::kNumericCentral), x),
              1e-6);
    auto make_loop = [&](DiffMode mode) {
      return ClosedLoopError::Create(mode, 1e-6, model, kc, 0.001, 0.01);
    };
    EXPECT_LT(jacobian_mismatch(make_loop(DiffMode::kAutomatic), make_loop(DiffMode::kNumericCentral), x),
              1e-6);
    auto make_inertial = [&](DiffMode mode) {
      return InertialError::Create(mode, 1e-6, model, kc, sample.inertial->roll_rad,
                                   sample.inertial->pitch_rad, 0.003);
    };
    EXPECT_LT(
        jacobian_mismatch(make_inertial(DiffMode::kAutomatic), make_inertial(DiffMode::kNumericCentral), x),
        1e-6);
  }
}

// The corners of a sample share one camera chain: each gives exactly what its own automatic
// cost function gives, with or without derivatives, at one point after another (so a value kept
// for the last point is never returned for the next), whichever corner asks first.
TEST_F(ResidualTest, CornersSharingTheirSamplesChainEqualTheirOwnAutomaticCosts) {
  const CalibrationSample& sample = samples.samples[3];
  SampleKinematics k = sample_kinematics(sample, "test");
  k.camera = kinematics::camera_from_name(sample.camera);
  const camera::CameraIntrinsics& intr = default_setup().cameras.at(sample.camera);
  const CornerCostFactory shared(model, k, DiffMode::kAutomatic, 1e-6);
  std::vector<std::unique_ptr<ceres::CostFunction>> cached, own;
  for (const CornerObservation& c : sample.corners) {
    const Eigen::Vector3d corner = default_setup().board.corner_in_feet(c.id);
    const Eigen::Vector2d ray = intr.undistort_to_normalized(c.uv_px);
    cached.emplace_back(shared.image(intr, corner, c.uv_px, 0.5));
    own.emplace_back(
        ReprojectionError::Create(DiffMode::kAutomatic, 1e-6, model, k, intr, corner, c.uv_px, 0.5));
    cached.emplace_back(shared.ground(ray, corner, 0.005));
    own.emplace_back(GroundPlaneError::Create(DiffMode::kAutomatic, 1e-6, model, k, ray, corner, 0.005));
  }
  ASSERT_GE(cached.size(), 8u);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1 * kDeg, 1 * kDeg);
  ParamVector p = x;
  for (int point = 0; point < 6; ++point) {
    for (double& v : p) v += u(rng);
    const bool with_jacobian = point % 3 != 1;  // values alone in between
    for (std::size_t n = 0; n < cached.size(); ++n) {
      const std::size_t i = point % 2 == 0 ? n : cached.size() - 1 - n;  // both orders
      double r_cached[2], r_own[2], j_cached[2 * kNumParams], j_own[2 * kNumParams];
      const double* params[] = {p.data()};
      double* jc[] = {j_cached};
      double* jo[] = {j_own};
      ASSERT_TRUE(cached[i]->Evaluate(params, r_cached, with_jacobian ? jc : nullptr));
      ASSERT_TRUE(own[i]->Evaluate(params, r_own, with_jacobian ? jo : nullptr));
      for (int row = 0; row < 2; ++row) EXPECT_DOUBLE_EQ(r_cached[row], r_own[row]) << "cost " << i;
      if (!with_jacobian) continue;
      for (int e = 0; e < 2 * kNumParams; ++e) EXPECT_DOUBLE_EQ(j_cached[e], j_own[e]) << "cost " << i;
    }
  }
}

TEST_F(ResidualTest, ResidualsVanishAtTheHiddenOffsets) {
  for (CornerResidual kind : {CornerResidual::kImage, CornerResidual::kGround}) {
    settings.corner_residual = kind;
    const ResidualJacobian at_truth = residual_jacobian(default_setup(), samples, settings, hidden);
    EXPECT_LT(at_truth.residuals.cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_EQ(at_truth.row_labels.size(), static_cast<std::size_t>(at_truth.residuals.size()));
    const ResidualJacobian away = residual_jacobian(default_setup(), samples, settings, x);
    EXPECT_GT(away.residuals.cwiseAbs().maxCoeff(), 1.0);
  }
}

TEST_F(ResidualTest, ClosedLoopMakesTheRightLegObservable) {
  const ResidualJacobian with_loop = residual_jacobian(default_setup(), samples, settings, hidden);
  settings.closed_loop_residual = false;  // the report's formulation: torso from the left leg only
  const ResidualJacobian left_only = residual_jacobian(default_setup(), samples, settings, hidden);
  for (int p = kRHipRoll; p <= kRAnkleRoll; ++p) {
    EXPECT_EQ(left_only.jacobian.col(p).norm(), 0.0) << kParamNames[p];
    EXPECT_GT(with_loop.jacobian.col(p).norm(), 1.0) << kParamNames[p];
  }
  auto rank = [](const Eigen::MatrixXd& jac, const ParamMask& enabled) {
    std::vector<int> cols;
    for (int i = 0; i < kNumParams; ++i) {
      if (enabled[i]) cols.push_back(i);
    }
    Eigen::MatrixXd a(jac.rows(), static_cast<Eigen::Index>(cols.size()));
    for (std::size_t k = 0; k < cols.size(); ++k) a.col(static_cast<Eigen::Index>(k)) = jac.col(cols[k]);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(a);
    svd.setThreshold(1e-9);
    return static_cast<int>(svd.rank());
  };
  const ParamMask enabled = CalibrationSettings::defaults().enabled;  // 21 parameters
  EXPECT_EQ(rank(with_loop.jacobian, enabled), 21);
  EXPECT_EQ(rank(left_only.jacobian, enabled), 16);  // the 5 right-leg offsets never enter
}

}  // namespace
}  // namespace naoloop::calibration
