// Observability: the analysis of a Jacobian (rank, indices, directions by name) and the rank claims
// of the MRL-SPL report on numbers, with the fixtures in tests/calibration/pose_planning/poses/ (one hip
// height, bottom camera, 18 parameters: the top camera's are disabled) and the planned set.
#include "calibration/pose_planning/observability.h"

#include <gtest/gtest.h>

#include <set>

#include "planning_support.h"

namespace naoloop::pose_planning {
namespace {

using calibration::kNumParams;
using testing::default_setup;
using testing::fixture;

TEST(AnalyseJacobian, IndicesOfADiagonalJacobian) {
  // J = diag(4, 2, 1): s = (4, 2, 1).
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(5, 3);
  j(0, 0) = 2.0;
  j(1, 1) = 4.0;
  j(2, 2) = 1.0;
  const std::vector<int> params = {calibration::kHeadYaw, calibration::kHeadPitch, calibration::kImuRoll};
  const ObservabilityReport r = analyse_jacobian(j, params, 4);
  EXPECT_TRUE(r.full_rank());
  EXPECT_NEAR(r.condition_number, 4.0, 1e-12);
  EXPECT_NEAR(r.o1, 2.0 / 2.0, 1e-12);  // (4*2*1)^(1/3) / sqrt(4)
  EXPECT_NEAR(r.o2, 0.25, 1e-12);
  EXPECT_NEAR(r.o3, 1.0, 1e-12);
  EXPECT_NEAR(r.o4, 0.25, 1e-12);
  EXPECT_NEAR(r.o5, 1.0 / (0.25 + 0.5 + 1.0), 1e-12);
  EXPECT_NEAR(r.log_det, 2.0 * std::log(8.0), 1e-12);
  EXPECT_NEAR(r.bound_rad[0], 0.5, 1e-12);  // 1 / 2
  EXPECT_NEAR(r.bound_rad[1], 0.25, 1e-12);
  EXPECT_NEAR(r.bound_rad[2], 1.0, 1e-12);
  EXPECT_EQ(r.weakest.text, "ImuRoll");
}

TEST(AnalyseJacobian, NamesTheUnobservableDirections) {
  // Columns a, b, c, d: only a - b, c and d are seen; a + b is not.
  Eigen::MatrixXd j(3, 4);
  j << 1, -1, 0, 0,  //
      0, 0, 3, 0,    //
      0, 0, 0, 2;
  const std::vector<int> params = {calibration::kLHipRoll, calibration::kRHipRoll, calibration::kHeadYaw,
                                   calibration::kHeadPitch};
  const ObservabilityReport r = analyse_jacobian(j, params, 1);
  EXPECT_FALSE(r.full_rank());
  EXPECT_EQ(r.rank, 3);
  EXPECT_TRUE(std::isinf(r.condition_number));
  EXPECT_TRUE(std::isinf(r.bound_rad[0]));
  ASSERT_EQ(r.unobservable.size(), 1u);
  EXPECT_EQ(r.unobservable[0].text, "LHipRoll + RHipRoll");
  // A zero column reads as the parameter alone; a scaled combination keeps its coefficient.
  Eigen::MatrixXd k(2, 3);
  k << 1, 0, 2,  //
      0, 0, 0;
  const ObservabilityReport s =
      analyse_jacobian(k, {calibration::kHeadYaw, calibration::kHeadPitch, calibration::kImuRoll}, 1);
  ASSERT_EQ(s.unobservable.size(), 2u);
  std::set<std::string> texts = {s.unobservable[0].text, s.unobservable[1].text};
  EXPECT_TRUE(texts.count("HeadPitch")) << s.unobservable[0].text << " / " << s.unobservable[1].text;
  EXPECT_TRUE(texts.count("HeadYaw - 0.50 ImuRoll"))
      << s.unobservable[0].text << " / " << s.unobservable[1].text;
}

TEST(Observability, LeftLegOnlyLosesTheRightLegWhichTheClosedLoopRecovers) {
  const auto settings = testing::settings_without_top_camera();
  const std::vector<std::string> right_leg = {"RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch",
                                              "RAnkleRoll"};
  for (const char* name : {"roll_only", "pitch_only", "roll_and_pitch"}) {
    const auto poses = read_pose_file(fixture(name));
    ObserveOptions left;
    left.formulation = Formulation::kLeftLegOnly;
    const ObservabilityReport l = observe_poses(default_setup(), settings, poses, left);
    EXPECT_EQ(l.params.size(), 18u);
    EXPECT_EQ(l.rank, 13) << name;
    std::set<std::string> lost;
    for (const auto& d : l.unobservable) lost.insert(d.text);
    EXPECT_EQ(lost, std::set<std::string>(right_leg.begin(), right_leg.end())) << name;
    const ObservabilityReport c = observe_poses(default_setup(), settings, poses);
    EXPECT_TRUE(c.full_rank()) << name;
    EXPECT_LT(c.condition_number, 1200.0) << name;
  }
}

TEST(Observability, WithoutTorsoRotationTheTorsoYawHidesBehindHeadYaw) {
  // One stance, only the head moves: the left-leg formulation also loses a rotation of the torso
  // about its own z axis, which looks exactly like a HeadYaw offset. The closed loop pins it, but
  // the set is the worst conditioned of the four.
  const auto settings = testing::settings_without_top_camera();
  const auto flat = read_pose_file(fixture("flat"));
  ObserveOptions left;
  left.formulation = Formulation::kLeftLegOnly;
  const ObservabilityReport l = observe_poses(default_setup(), settings, flat, left);
  EXPECT_EQ(l.rank, 12);
  bool yaw_direction = false;
  for (const auto& d : l.unobservable) {
    std::set<int> terms;
    for (const auto& t : d.terms) terms.insert(t.param);
    yaw_direction =
        yaw_direction || (terms.count(calibration::kHipYawPitch) && terms.count(calibration::kHeadYaw));
  }
  EXPECT_TRUE(yaw_direction);
  const ObservabilityReport closed = observe_poses(default_setup(), settings, flat);
  EXPECT_TRUE(closed.full_rank());
  const ObservabilityReport both =
      observe_poses(default_setup(), settings, read_pose_file(fixture("roll_and_pitch")));
  EXPECT_GT(closed.condition_number, 1.5 * both.condition_number);
}

TEST(Observability, TheTopCameraNeedsTheTorsoLeaningForward) {
  // Upright, no head pitch within the limits shows the top camera the whole marker.
  const auto settings = calibration::CalibrationSettings::defaults();
  const auto limits = default_setup().model.limits_rad("HeadPitch");
  for (double pitch = limits[0]; pitch <= limits[1]; pitch += 0.02) {
    CalibrationPose pose;
    pose.camera = "top";
    pose.stance.hip_height_m = 0.21;
    pose.stance.head_pitch_rad = pitch;
    EXPECT_FALSE(plan_pose(default_setup(), settings.feet, pose).usable()) << pitch;
  }
}

TEST(Observability, PlannedPoseFileIsFullRankAndLeftLegOnlyLosesTheRightLeg) {
  const auto settings = calibration::load_default_settings();
  const auto poses = read_pose_file(default_pose_file());
  const ObservabilityReport closed = observe_poses(default_setup(), settings, poses);
  EXPECT_TRUE(closed.full_rank());
  EXPECT_EQ(closed.params.size(), 21u);
  EXPECT_LE(poses.size(), 8u);
  ObserveOptions left;
  left.formulation = Formulation::kLeftLegOnly;
  const ObservabilityReport l = observe_poses(default_setup(), settings, poses, left);
  EXPECT_EQ(l.rank, 16);
  for (const auto& d : l.unobservable) {
    ASSERT_EQ(d.terms.size(), 1u) << d.text;
    EXPECT_TRUE(calibration::is_leg_param(d.terms[0].param) && d.text[0] == 'R') << d.text;
  }
}

TEST(Observability, WhiteningForEncoderNoiseOnlyLowersTheInformation) {
  const auto settings = calibration::load_default_settings();
  const auto poses = read_pose_file(default_pose_file());
  ObserveOptions noisy;
  noisy.joint_noise_rad = 0.025 * testing::kDeg;
  const ObservabilityReport a = observe_poses(default_setup(), settings, poses);
  const ObservabilityReport b = observe_poses(default_setup(), settings, poses, noisy);
  ASSERT_TRUE(a.full_rank() && b.full_rank());
  EXPECT_LT(b.log_det, a.log_det);
  for (std::size_t i = 0; i < a.params.size(); ++i) EXPECT_GE(b.bound_rad[i], a.bound_rad[i] * (1 - 1e-9));
}

}  // namespace
}  // namespace naoloop::pose_planning
