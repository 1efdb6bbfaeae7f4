// The solver: exact recovery on noise-free data, honest uncertainties on noisy data, convergence
// from several degrees, verdicts, and rejection of malformed samples.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "calibration/core/ground_projection.h"
#include "calibration/core/sample_checks.h"
#include "platform/robot/nao_joints.h"
#include "platform/util/input_error.h"
#include "test_support.h"

namespace naoloop::calibration {
namespace {

using testing::default_setup;
using testing::kDeg;
using testing::max_error_deg;
using testing::synthetic;

TEST(Solver, RecoversHiddenOffsetsExactlyWithAutomaticDerivatives) {
  const CalibrationSettings settings = CalibrationSettings::defaults();
  const ParamVector hidden = random_offsets(settings.enabled, 4 * kDeg, 21);
  const CalibrationResult r = calibrate(default_setup(), synthetic(hidden), settings);
  EXPECT_TRUE(r.converged) << r.termination;
  EXPECT_LT(max_error_deg(r, hidden), 1e-6);
  EXPECT_LT(r.rms_px, 1e-6);
  EXPECT_TRUE(r.verdict.accepted) << (r.verdict.reasons.empty() ? "" : r.verdict.reasons.front());
  EXPECT_TRUE(r.covariance_ok);
  EXPECT_EQ(r.free_parameters, 21);
  EXPECT_NE(r.hip_yaw_pitch_model.find("one motor"), std::string::npos);
}

TEST(Solver, CentralDifferencesAndGroundResidualAlsoRecover) {
  CalibrationSettings settings = CalibrationSettings::defaults();
  const ParamVector hidden = random_offsets(settings.enabled, 4 * kDeg, 22);
  const SampleSet samples = synthetic(hidden);
  settings.diff = DiffMode::kNumericCentral;
  const CalibrationResult numeric = calibrate(default_setup(), samples, settings);
  EXPECT_TRUE(numeric.converged);
  EXPECT_LT(max_error_deg(numeric, hidden), 1e-6);
  settings.diff = DiffMode::kAutomatic;
  settings.corner_residual = CornerResidual::kGround;
  const CalibrationResult ground = calibrate(default_setup(), samples, settings);
  EXPECT_TRUE(ground.converged);
  EXPECT_LT(max_error_deg(ground, hidden), 1e-6);
  EXPECT_LT(ground.ground_rms_m, 1e-9);
}

TEST(Solver, ConvergesFromSixAndAHalfDegreesWithNoise) {
  const CalibrationSettings settings = CalibrationSettings::defaults();
  const ParamVector hidden = random_offsets(settings.enabled, 6.5 * kDeg, 23);
  const CalibrationResult r = calibrate(default_setup(), synthetic(hidden, 0.5, 99), settings);
  EXPECT_TRUE(r.converged);
  EXPECT_TRUE(r.verdict.accepted) << (r.verdict.reasons.empty() ? "" : r.verdict.reasons.front());
  EXPECT_NEAR(r.rms_px, 0.5 * std::sqrt(2.0), 0.15);  // the noise, not a local minimum
  for (int i = 0; i < kNumParams; ++i) {
    if (!r.enabled[i]) continue;
    EXPECT_LT(std::abs(r.estimate_rad[i] - hidden[i]), 4.5 * r.std_rad[i]) << kParamNames[i];
  }
}

TEST(Solver, StagedReleaseAndSettingsFromYaml) {
  const std::string path = ::testing::TempDir() + "/staged.yaml";
  std::ofstream(path) << "solver:\n  stages:\n"
                         "    - {name: cameras, legs: false, head: true, cameras: true, imu: false}\n"
                         "    - {name: all}\n"
                         "parameters:\n  RHipYawPitchDelta: true\n";
  const CalibrationSettings settings = load_settings(path);
  ASSERT_EQ(settings.stages.size(), 2u);
  EXPECT_FALSE(settings.stages[0].frees(kLKneePitch));
  EXPECT_TRUE(settings.stages[1].frees(kLKneePitch));
  ParamVector hidden = random_offsets(settings.enabled, 4 * kDeg, 27);
  hidden[kRHipYawPitchDelta] = 0.5 * kDeg;  // a small linkage twist
  const CalibrationResult r = calibrate(default_setup(), synthetic(hidden), settings);
  ASSERT_EQ(r.stages.size(), 4u);  // the two configured stages, then the two GLS rounds
  EXPECT_EQ(r.stages[0].name, "cameras");
  EXPECT_EQ(r.stages[1].name, "all");
  EXPECT_EQ(r.stages[2].name, "joint-noise GLS 1");
  EXPECT_EQ(r.free_parameters, 22);
  EXPECT_LT(max_error_deg(r, hidden), 1e-6);
  EXPECT_NE(r.hip_yaw_pitch_model.find("RHipYawPitchDelta (estimated)"), std::string::npos);
}

TEST(Solver, StandardDeviationsMatchTheScatter) {
  // Same poses and offsets, different pixel noise: the reported std must describe the scatter.
  CalibrationSettings settings = CalibrationSettings::defaults();
  settings.stages.clear();
  settings.max_starts = 1;
  settings.joint_sigma_rad = 0.0;  // the synthetic joint readings are exact
  const ParamVector hidden = random_offsets(settings.enabled, 2 * kDeg, 24);
  double sum_z2 = 0.0;
  int n = 0;
  for (unsigned seed = 0; seed < 8; ++seed) {
    const CalibrationResult r = calibrate(default_setup(), synthetic(hidden, 0.5, 1000 + seed), settings);
    ASSERT_TRUE(r.covariance_ok);
    for (int i = 0; i < kNumParams; ++i) {
      if (!r.enabled[i]) continue;
      const double z = (r.estimate_rad[i] - hidden[i]) / r.std_rad[i];
      sum_z2 += z * z;
      ++n;
    }
  }
  const double mean_z2 = sum_z2 / n;  // 1 for honest standard deviations
  EXPECT_GT(mean_z2, 0.5);
  EXPECT_LT(mean_z2, 1.6);
}

TEST(Solver, LeftLegOnlyIsRejectedAsIllConditioned) {
  CalibrationSettings settings = CalibrationSettings::defaults();
  settings.closed_loop_residual = false;
  settings.max_starts = 1;
  const ParamVector hidden = random_offsets(settings.enabled, 2 * kDeg, 25);
  const CalibrationResult r = calibrate(default_setup(), synthetic(hidden), settings);
  EXPECT_FALSE(r.verdict.accepted);
  bool ill = false;
  for (const std::string& reason : r.verdict.reasons)
    ill |= reason.find("ill-conditioned") != std::string::npos;
  EXPECT_TRUE(ill);
}

TEST(Solver, BadFitIsRejectedWithTheReason) {
  CalibrationSettings settings = CalibrationSettings::defaults();
  settings.max_starts = 1;
  const ParamVector hidden = random_offsets(settings.enabled, 2 * kDeg, 26);
  settings.corner_sigma_px = 0.05;  // claims far better corners than the 3 px noise in the data
  settings.max_rms_px = 1.0;
  const CalibrationResult r = calibrate(default_setup(), synthetic(hidden, 3.0, 5), settings);
  EXPECT_FALSE(r.verdict.accepted);
  ASSERT_FALSE(r.verdict.reasons.empty());
  EXPECT_NE(r.verdict.reasons.front().find("residual too high"), std::string::npos)
      << r.verdict.reasons.front();
}

// Malformed samples: each is rejected with a message naming the problem.
class MalformedSamples : public ::testing::Test {
 protected:
  void expect_rejected(const std::string& fragment) {
    try {
      validate_samples(default_setup(), samples, settings);
      FAIL() << "accepted; expected a message with '" << fragment << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }
  CalibrationSettings settings = CalibrationSettings::defaults();
  SampleSet samples = synthetic(ParamVector{});
};

TEST_F(MalformedSamples, NaNJoint) {
  samples.samples[3].joint_angles_rad["LKneePitch"] = std::nan("");
  expect_rejected("sample 3 ('s03'): joint_angles_rad.LKneePitch: joint 'LKneePitch' is NaN");
}
TEST_F(MalformedSamples, MissingJoint) {
  samples.samples[2].joint_angles_rad.erase("RAnkleRoll");
  expect_rejected("joint 'RAnkleRoll' missing");
}
TEST_F(MalformedSamples, UnknownJoint) {
  samples.samples[0].joint_angles_rad["LToe"] = 0.0;
  expect_rejected("unknown joint 'LToe'");
}
TEST_F(MalformedSamples, UnknownCamera) {
  samples.samples[1].camera = "left";
  expect_rejected("unknown camera 'left'");
}
TEST_F(MalformedSamples, TooFewCorners) {
  samples.samples[4].corners.resize(3);
  expect_rejected("3 corners, at least 4 needed");
}
TEST_F(MalformedSamples, NaNPixel) {
  samples.samples[5].corners[2].uv_px.y() = std::nan("");
  expect_rejected("NaN or infinite pixel");
}
TEST_F(MalformedSamples, CornerIdNotOnTheBoard) {
  samples.samples[5].corners[0].id = 12;
  expect_rejected("corner id 12 not on the marker");
}
TEST_F(MalformedSamples, DuplicateCorner) {
  samples.samples[5].corners[1].id = samples.samples[5].corners[0].id;
  expect_rejected("appears twice");
}
TEST_F(MalformedSamples, InertialNaN) {
  samples.samples[6].inertial->roll_rad = std::nan("");
  expect_rejected("inertial angle is NaN");
}
TEST_F(MalformedSamples, HipYawPitchReadingsDisagree) {
  samples.samples[0].joint_angles_rad["RHipYawPitch"] =
      samples.samples[0].joint_angles_rad["LHipYawPitch"] + 0.1;
  expect_rejected("RHipYawPitch differs from LHipYawPitch");
}
TEST_F(MalformedSamples, NotEnoughData) {
  samples.samples.resize(1);
  samples.samples[0].corners.resize(4);  // 8 + 6 + 2 residuals for 18 parameters
  expect_rejected("more samples or corners needed");
  samples.samples.clear();
  expect_rejected("no samples");
}

TEST_F(MalformedSamples, BadInputIsAnInputErrorNamingSourceSampleAndField) {
  samples.source = "nao-23.json";
  samples.samples[3].joint_angles_rad["LKneePitch"] = 3.5;  // 200 deg: no knee bends that far
  try {
    validate_samples(default_setup(), samples, settings);
    FAIL() << "accepted a knee reading of 200 deg";
  } catch (const util::InputError& e) {
    EXPECT_EQ(e.source(), "nao-23.json");
    EXPECT_EQ(e.field(), "sample 3 ('s03'): joint_angles_rad.LKneePitch");
    EXPECT_NE(std::string(e.what()).find("outside its range"), std::string::npos) << e.what();
  }
}
TEST_F(MalformedSamples, JointReadingOutsideItsRange) {
  samples.samples[1].joint_angles_rad["HeadPitch"] = -1.2;  // range -38.5 .. 29.5 deg
  expect_rejected(
      "sample 1 ('s01'): joint_angles_rad.HeadPitch: joint 'HeadPitch' reads -68.75 deg, outside");
}
TEST_F(MalformedSamples, JointReadingWithinAnOffsetOfItsRangeIsAccepted) {
  // A measured reading carries the joint's offset: a few degrees beyond the range are real data.
  const robot::JointLimits limits = robot::joint_limits(robot::Joint::kHeadPitch);
  samples.samples[1].joint_angles_rad["HeadPitch"] = limits.upper_rad + 5 * kDeg;
  EXPECT_NO_THROW(validate_samples(default_setup(), samples, settings));
}
TEST_F(MalformedSamples, RepeatedSampleId) {
  samples.samples[4].id = samples.samples[2].id;
  expect_rejected("sample 4 ('s02'): id: sample id 's02' already used by sample 2");
}
TEST_F(MalformedSamples, SampleCopiedUnderAnotherId) {
  CalibrationSample copy = samples.samples[0];
  copy.id = "s00-again";
  std::reverse(copy.corners.begin(), copy.corners.end());  // the order of the corners does not matter
  samples.samples.push_back(copy);
  expect_rejected("repeats sample 0 ('s00')");
}
TEST_F(MalformedSamples, CornerFarOutsideTheImage) {
  samples.samples[2].corners[1].uv_px = Eigen::Vector2d(5000.0, 100.0);
  expect_rejected("sample 2 ('s02'): corners[1]: corner");
  expect_rejected("far outside the 640 x 480 image");
}
TEST_F(MalformedSamples, CornerOutsideAGivenImageSize) {
  samples.samples[2].image_width_px = 320;
  samples.samples[2].image_height_px = 240;
  samples.samples[2].corners[0].uv_px = Eigen::Vector2d(600.0, 100.0);  // inside 640 x 480, not 320 x 240
  expect_rejected("far outside the 320 x 240 image");
}
TEST_F(MalformedSamples, ImpossibleCornerIdsAndCounts) {
  samples.samples[5].corners[0].id = -1;
  expect_rejected("corners[0].id: corner id -1 is negative");
  samples = synthetic(ParamVector{});
  samples.samples[5].corners.resize(kMaxCornersPerSample + 1, samples.samples[5].corners[0]);
  expect_rejected("101 corners, more than the limit of 100");
}
TEST_F(MalformedSamples, ImpossibleImageSize) {
  samples.samples[0].image_width_px = 100000;
  samples.samples[0].image_height_px = 75000;
  expect_rejected("image_size_px: bad image size 100000 x 75000 (each side 1 .. 8192 px)");
}
TEST_F(MalformedSamples, TooManySamples) {
  const std::vector<CalibrationSample> one_set = samples.samples;
  while (samples.samples.size() <= kMaxSamples) {
    for (CalibrationSample s : one_set) {
      s.id = "s" + std::to_string(samples.samples.size());
      s.joint_angles_rad["HeadYaw"] += 1e-6 * static_cast<double>(samples.samples.size());
      samples.samples.push_back(s);
    }
  }
  expect_rejected("samples: " + std::to_string(samples.samples.size()) +
                  " samples, more than the limit of 1000");
}
TEST(Solver, NoEnabledParameterIsBadInputNotACrash) {
  CalibrationSettings settings = CalibrationSettings::defaults();
  settings.enabled.fill(false);
  EXPECT_THROW(
      {
        try {
          calibrate(default_setup(), synthetic(ParamVector{}), settings);
        } catch (const util::InputError& e) {
          EXPECT_NE(std::string(e.what()).find("no parameter is enabled"), std::string::npos) << e.what();
          throw;
        }
      },
      util::InputError);
  // Only parameters the samples cannot reach: nothing is left to estimate.
  settings.enabled[kImuRoll] = settings.enabled[kImuPitch] = true;
  SampleSet no_inertial = synthetic(ParamVector{});
  for (CalibrationSample& s : no_inertial.samples) s.inertial.reset();
  EXPECT_THROW(calibrate(default_setup(), no_inertial, settings), util::InputError);
}
TEST(Solver, RepeatedSamplesAreRefusedNotSolvedWithTooSmallDeviations) {
  SampleSet samples = synthetic(ParamVector{}, 0.3);
  const std::size_t n = samples.samples.size();
  for (std::size_t i = 0; i < n; ++i) {
    CalibrationSample copy = samples.samples[i];
    copy.id += "-copy";
    samples.samples.push_back(copy);
  }
  EXPECT_THROW(calibrate(default_setup(), samples, CalibrationSettings::defaults()), util::InputError);
}

// Mean squared |error| / std over a few noisy sample sets with joint reading noise.
double mean_z2_with_joint_noise(double joint_sigma_in_solver_rad) {
  CalibrationSettings settings = CalibrationSettings::defaults();
  settings.max_starts = 1;
  settings.joint_sigma_rad = joint_sigma_in_solver_rad;
  const ParamVector hidden = random_offsets(settings.enabled, 2 * kDeg, 25);
  double sum_z2 = 0.0;
  int n = 0;
  for (unsigned seed = 0; seed < 8; ++seed) {
    SyntheticOptions options;
    options.hidden_offsets_rad = hidden;
    options.pixel_noise_px = 0.3;
    options.joint_noise_rad = 0.08 * kDeg;  // shared by every residual of its sample
    options.seed = 2000 + seed;
    const SampleSet samples =
        make_synthetic_samples(default_setup(), settings.feet, default_calibration_poses(), options);
    const CalibrationResult r = calibrate(default_setup(), samples, settings);
    EXPECT_TRUE(r.covariance_ok);
    for (int i = 0; i < kNumParams; ++i) {
      if (!r.enabled[i]) continue;
      const double z = (r.estimate_rad[i] - hidden[i]) / r.std_rad[i];
      sum_z2 += z * z;
      ++n;
    }
  }
  return sum_z2 / n;
}

TEST(Solver, JointReadingNoiseIsWhitenedSoTheStandardDeviationsStayHonest) {
  // The robust solve alone treats a sample's residuals as independent: its sigmas are too small
  // when the joint readings are noisy. Whitening the readings' error (GLS) makes them honest.
  const double whitened = mean_z2_with_joint_noise(0.08 * kDeg);
  const double independent = mean_z2_with_joint_noise(0.0);
  EXPECT_GT(whitened, 0.4);
  EXPECT_LT(whitened, 1.8);
  EXPECT_GT(independent, 2.0 * whitened) << "whitened " << whitened << ", independent " << independent;
}

TEST(Settings, JointSigmaAndTaskVerdictAreRead) {
  const CalibrationSettings file = load_default_settings();
  const CalibrationSettings built_in = CalibrationSettings::defaults();
  EXPECT_DOUBLE_EQ(file.joint_sigma_rad, built_in.joint_sigma_rad);
  EXPECT_DOUBLE_EQ(file.max_ground_std_1m_m, built_in.max_ground_std_1m_m);
  EXPECT_DOUBLE_EQ(file.max_ground_std_3m_m, built_in.max_ground_std_3m_m);
  EXPECT_DOUBLE_EQ(file.max_torso_std_rad, built_in.max_torso_std_rad);
  EXPECT_DOUBLE_EQ(file.max_std_rad, built_in.max_std_rad);
  const std::string path = ::testing::TempDir() + "/bad_joint_sigma.yaml";
  std::ofstream(path) << "sigmas:\n  joint_deg: -1\n";
  try {
    load_settings(path);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("joint_deg"), std::string::npos) << e.what();
  }
}

TEST(Settings, FileMatchesBuiltInDefaultsAndNamesErrors) {
  const CalibrationSettings file = load_default_settings();
  const CalibrationSettings built_in = CalibrationSettings::defaults();
  EXPECT_EQ(file.enabled, built_in.enabled);
  EXPECT_EQ(file.stages.size(), built_in.stages.size());
  EXPECT_DOUBLE_EQ(file.corner_sigma_px, built_in.corner_sigma_px);
  EXPECT_DOUBLE_EQ(file.loop_rotation_sigma_rad, built_in.loop_rotation_sigma_rad);
  EXPECT_DOUBLE_EQ(file.max_rms_px, built_in.max_rms_px);
  EXPECT_DOUBLE_EQ(file.feet.right_sole_in_feet.translation.y(), -0.05);
  const std::string path = ::testing::TempDir() + "/bad_settings.yaml";
  std::ofstream(path) << "parameters:\n  LKnee: true\n";
  try {
    load_settings(path);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("parameters.LKnee (line 2): unknown parameter"), std::string::npos)
        << e.what();
  }
}

TEST(GroundProjection, ErrorGrowsWithDistance) {
  ParamVector truth{};
  ParamVector estimate{};
  estimate[kTopCameraY] = 1.0 * kDeg;  // 1 deg of camera tilt
  const auto errors = ground_projection_errors(default_setup(), CalibrationSettings::defaults().feet,
                                               kinematics::CameraId::kTop, truth, estimate, {1.0, 3.0});
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_GT(errors[0].error_m, 0.02);
  EXPECT_LT(errors[0].error_m, 0.08);
  EXPECT_GT(errors[1].error_m, 5 * errors[0].error_m);
  const auto exact = ground_projection_errors(default_setup(), CalibrationSettings::defaults().feet,
                                              kinematics::CameraId::kTop, truth, truth, {1.0, 3.0});
  EXPECT_LT(exact[1].error_m, 1e-9);
}

}  // namespace
}  // namespace naoloop::calibration
