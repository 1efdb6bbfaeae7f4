// The pose planner: its plan is fully observable, small, usable at the station (plan_pose) and
// keeps every joint on one backlash side; the shipped pose file is such a plan; settings and the
// pose file's approach block are read and checked.
#include <gtest/gtest.h>

#include <fstream>

#include "calibration/pose_planning/pose_planner.h"
#include "planning_support.h"

namespace naoloop::pose_planning {
namespace {

using testing::default_setup;
using testing::kDeg;

const PosePlan& default_plan() {
  static const PosePlan plan = plan_poses(default_setup(), calibration::load_default_settings(),
                                          load_planner_settings(default_planner_settings_file()));
  return plan;
}

TEST(Planner, PlanIsFullRankSmallAndUsable) {
  const PosePlan& plan = default_plan();
  const PlannerSettings planner = load_planner_settings(default_planner_settings_file());
  ASSERT_GE(plan.chosen_step, 0);
  const PlanStep& step = plan.steps[static_cast<std::size_t>(plan.chosen_step)];
  EXPECT_TRUE(plan.targets_met);
  EXPECT_TRUE(step.observability.full_rank());
  EXPECT_EQ(step.observability.params.size(), 21u);
  EXPECT_LE(plan.poses.size(), 8u);
  EXPECT_EQ(plan.poses.size(), static_cast<std::size_t>(step.poses));
  EXPECT_LE(step.observability.condition_number, planner.max_condition_number);
  // The smallest such set: the one before misses a target.
  if (plan.chosen_step > 0) {
    EXPECT_FALSE(plan.steps[static_cast<std::size_t>(plan.chosen_step) - 1].meets_targets);
  }
  const auto settings = calibration::load_default_settings();
  for (const auto& pose : plan.poses) {
    const PlannedPose p = plan_pose(default_setup(), settings.feet, pose, planner.margin_px);
    EXPECT_TRUE(p.usable()) << (p.problems.empty() ? "" : p.problems.front());
    EXPECT_TRUE(plan_pose(default_setup(), settings.feet, approach_pose(pose, plan.approach_offset))
                    .stance.within_limits());
  }
  // Its own analysis agrees with observe.
  const ObservabilityReport again =
      observe_poses(default_setup(), settings, plan.poses,
                    ObserveOptions{Formulation::kClosedLoop, 1e-9, planner.joint_noise_rad});
  EXPECT_NEAR(again.log_det, step.observability.log_det, 1e-6 * std::abs(again.log_det));
}

TEST(Planner, EveryJointKeepsOneBacklashSide) {
  const PosePlan& plan = default_plan();
  const PlannerSettings planner = load_planner_settings(default_planner_settings_file());
  EXPECT_TRUE(plan.fixed_side_verified) << (plan.side_problems.empty() ? "" : plan.side_problems.front());
  const BacklashSides sides =
      backlash_sides(default_setup(), calibration::load_default_settings().feet, plan.poses, Approach::kFixed,
                     plan.approach_offset, planner.working, planner.min_approach_move_rad);
  for (const auto& s : sides.poses) EXPECT_EQ(s, sides.working);
  // Straight from pose to pose, some joint changes sides (the reason for the approach poses).
  const BacklashSides direct =
      backlash_sides(default_setup(), calibration::load_default_settings().feet, plan.poses,
                     Approach::kDirect, plan.approach_offset, planner.working, planner.min_approach_move_rad);
  bool changes = false;
  for (const auto& s : direct.poses) changes = changes || s != direct.working;
  EXPECT_TRUE(changes);
}

TEST(Planner, MorePosesNeverLoseInformation) {
  const PosePlan& plan = default_plan();
  for (std::size_t k = 1; k < plan.steps.size(); ++k) {
    if (!plan.steps[k - 1].observability.full_rank()) continue;
    EXPECT_GE(plan.steps[k].observability.log_det, plan.steps[k - 1].observability.log_det - 1e-9);
  }
}

TEST(Planner, ShippedPoseFileIsAPlannedSet) {
  const std::string path = default_pose_file();
  const auto poses = read_pose_file(path);
  const auto approach = read_approach_offset(path);
  ASSERT_TRUE(approach.has_value());
  const PlannerSettings planner = load_planner_settings(default_planner_settings_file());
  const auto settings = calibration::load_default_settings();
  EXPECT_LE(poses.size(), 8u);
  for (const auto& pose : poses) {
    const PlannedPose p = plan_pose(default_setup(), settings.feet, pose);
    EXPECT_TRUE(p.usable()) << (p.problems.empty() ? "" : p.problems.front());
  }
  const BacklashSides sides = backlash_sides(default_setup(), settings.feet, poses, Approach::kFixed,
                                             *approach, planner.working, planner.min_approach_move_rad);
  for (const auto& s : sides.poses) EXPECT_EQ(s, sides.working);
}

TEST(Planner, SettingsAreCheckedByName) {
  const std::string path = ::testing::TempDir() + "/planner_bad.yaml";
  std::ofstream(path) << "selection:\n  max_pose: 3\n";
  try {
    load_planner_settings(path);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_pose"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "candidates:\n  torso_roll_deg: [0, x]\n";
  EXPECT_THROW(load_planner_settings(path), std::invalid_argument);
  std::ofstream(path) << "approach:\n  offset: {torso_roll_deg: 3}\nselection:\n  max_poses: 4\n";
  const PlannerSettings s = load_planner_settings(path);
  EXPECT_NEAR(s.approach_offset.torso_roll_rad, 3 * kDeg, 1e-12);
  EXPECT_NEAR(s.approach_offset.hip_height_m, PlannerSettings::defaults().approach_offset.hip_height_m,
              1e-12);
  EXPECT_EQ(s.max_poses, 4);
  EXPECT_THROW(criterion_from_name("e-optimal"), std::invalid_argument);
}

TEST(Planner, PlanFileRoundTrips) {
  const PosePlan& plan = default_plan();
  const PlannerSettings planner = load_planner_settings(default_planner_settings_file());
  const std::string path = ::testing::TempDir() + "/planned.yaml";
  std::ofstream(path) << plan_to_yaml(plan, planner);
  const auto poses = read_pose_file(path);
  ASSERT_EQ(poses.size(), plan.poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_NEAR(poses[i].stance.torso_pitch_rad, plan.poses[i].stance.torso_pitch_rad, 1e-8);
    EXPECT_NEAR(poses[i].stance.head_yaw_rad, plan.poses[i].stance.head_yaw_rad, 1e-8);
    EXPECT_EQ(poses[i].camera, plan.poses[i].camera);
  }
  const auto approach = read_approach_offset(path);
  ASSERT_TRUE(approach.has_value());
  EXPECT_NEAR(approach->torso_pitch_rad, plan.approach_offset.torso_pitch_rad, 1e-6);
}

TEST(Planner, CentredHeadPutsTheMarkerInTheImageCentre) {
  kinematics::StancePose stance;
  stance.torso_pitch_rad = 20 * kDeg;
  stance.hip_height_m = 0.21;
  const auto head =
      centre_marker_head_angles(default_setup(), calibration::load_default_settings().feet, stance, "bottom");
  CalibrationPose pose;
  pose.stance = stance;
  pose.stance.head_yaw_rad = head[0];
  pose.stance.head_pitch_rad = head[1];
  const auto p = plan_pose(default_setup(), calibration::load_default_settings().feet, pose);
  EXPECT_EQ(p.corners_visible, 9);
  EXPECT_NEAR(head[0], 0.0, 1e-3);  // symmetric stance: straight ahead
}

}  // namespace
}  // namespace naoloop::pose_planning
