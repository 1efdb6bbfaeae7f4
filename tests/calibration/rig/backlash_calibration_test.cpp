// Backlash as a calibration parameter on the simulated worn robot, in-process: the station's way of
// taking samples (every joint approaching its target from below, the planner's revisits from above),
// the joint estimate of offsets and play, which joints' play is observable, and the offsets of the
// working stance's backlash state.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "calibration/core/backlash_solve.h"
#include "calibration/core/settings.h"
#include "calibration/core/synthetic.h"
#include "calibration/core/task_accuracy.h"
#include "calibration/pose_planning/backlash_planner.h"
#include "calibration/pose_planning/observability.h"
#include "calibration/rig/template_robot.h"
#include "platform/kinematics/stance_ik.h"

namespace naoloop {
namespace {

using calibration::kBacklashJointParams;
using calibration::kNumBacklashJoints;
constexpr double kDeg = M_PI / 180.0;
constexpr double kApproachRad = 2.0 * kDeg;

struct Rig {
  calibration::CalibrationSetup setup = calibration::CalibrationSetup::load_default();
  kinematics::FeetPlacement feet;
};

std::array<double, robot::kNumJoints> targets_for(const Rig& rig, const rig::TemplateRobot& robot,
                                                  const kinematics::StancePose& pose) {
  auto targets = robot.standing_targets();
  const auto stance = kinematics::solve_stance(rig.setup.model, rig.feet, pose);
  for (const auto& [name, angle] : stance.joint_angles_rad()) {
    if (auto i = robot::joint_index(name)) targets[*i] = angle;
  }
  return targets;
}

void settle(rig::TemplateRobot& robot) {
  robot.step(0.02);
  for (double t = 0; robot.moving() && t < 20.0; t += 0.02) robot.step(0.02);
}

// One sample as the station takes it: approach from `sign`'s side, the pose, settled, then the
// readings and the marker corners seen by the true camera (projection plus pixel noise).
calibration::CalibrationSample capture(const Rig& rig, rig::TemplateRobot& robot,
                                       const calibration::SyntheticPose& pose, int sign, std::mt19937& rng,
                                       const std::string& id) {
  const auto targets = targets_for(rig, robot, pose.stance);
  auto approach = targets;
  for (std::size_t j = 0; j <= robot::index(robot::Joint::kRAnkleRoll); ++j) {
    const bool head = j <= robot::index(robot::Joint::kHeadPitch);
    const bool leg = j >= robot::index(robot::Joint::kLHipYawPitch);
    if (head || leg) approach[j] -= sign * kApproachRad;
  }
  robot.command(approach);
  settle(robot);
  robot.command(targets);
  settle(robot);
  std::normal_distribution<double> noise(0.0, 0.3);
  const auto joints = robot.read_joints();
  const auto imu = robot.read_inertial();
  calibration::CalibrationSample sample;
  sample.id = id;
  sample.camera = pose.camera;
  sample.approach_sign = sign;
  for (std::size_t i = 0; i < robot::kNumJoints; ++i)
    sample.joint_angles_rad[std::string(robot::kJointNames[i])] = joints.position_rad[i];
  sample.inertial = calibration::InertialAngles{imu.torso_roll_rad, imu.torso_pitch_rad};
  const auto& intrinsics = rig.setup.cameras.at(pose.camera);
  const kinematics::Transformd to_optical =
      robot.optical_in_feet(kinematics::camera_from_name(pose.camera)).inverse();
  const auto corners = rig.setup.board.corners_in_feet();
  for (std::size_t c = 0; c < corners.size(); ++c) {
    const Eigen::Vector3d p = to_optical * corners[c];
    if (p.z() <= 0) continue;
    Eigen::Vector2d uv = intrinsics.project(p) + Eigen::Vector2d(noise(rng), noise(rng));
    if (intrinsics.inside_image(uv, 2.0)) sample.corners.push_back({static_cast<int>(c), uv});
  }
  return sample;
}

std::size_t wire_of(int joint) {
  const int param = kBacklashJointParams[joint];
  return param == calibration::kHipYawPitch ? robot::index(robot::Joint::kLHipYawPitch)
                                            : *robot::joint_index(calibration::kParamNames[param]);
}

// A worn robot (typical play 0.25 deg, per joint 0.1-0.4 deg): 20 poses from below, the planner's
// revisits from above. Every observable joint's play and every published offset (in the working
// stance's backlash state, with the robot's own physics) within 4 reported sigmas of the truth;
// the knees and the yaw joints (unloaded) are among the observable; joints above the wear threshold
// are named in the verdict; every play is known to better than the wear threshold (one sigma).
TEST(Backlash, AWornRobotsPlayIsMeasuredJointByJointWithinItsUncertainty) {
  Rig rig;
  rig::TemplateRobotOptions options;
  options.backlash_rad = 0.25 * kDeg;
  options.leg_speed_rad_s = 3.0;  // fast moves and settling keep the test short; backlash is unchanged
  options.head_speed_rad_s = 6.0;
  options.settle_time_s = 0.1;
  rig::TemplateRobot robot(rig.setup.model, rig.feet, 31, options);
  const auto poses = calibration::default_calibration_poses();
  const auto settings = calibration::load_default_settings();
  const auto backlash = calibration::default_backlash_settings();
  std::vector<pose_planning::CalibrationPose> plan_poses;
  for (const auto& p : poses) plan_poses.push_back({p.stance, p.camera});
  const pose_planning::BacklashPlan plan =
      pose_planning::plan_backlash_revisits(rig.setup, settings, backlash, plan_poses, 8);
  ASSERT_EQ(plan.revisits.size(), 8u);
  std::mt19937 rng(5);
  calibration::SampleSet samples;
  samples.robot_id = "worn";
  for (std::size_t i = 0; i < poses.size(); ++i)
    samples.samples.push_back(capture(rig, robot, poses[i], +1, rng, "b" + std::to_string(i)));
  for (int i : plan.revisits)
    samples.samples.push_back(
        capture(rig, robot, poses[static_cast<std::size_t>(i)], -1, rng, "a" + std::to_string(i)));

  const auto result = calibration::calibrate_with_backlash(rig.setup, samples, settings, backlash);
  ASSERT_TRUE(result.converged);
  ASSERT_TRUE(result.backlash.estimated);
  const auto& b = result.backlash;
  for (int k : {3, 8, 11}) EXPECT_TRUE(b.observable[k]) << calibration::kParamNames[kBacklashJointParams[k]];
  int observable = 0;
  for (int k = 0; k < kNumBacklashJoints; ++k) {
    if (!b.observable[k]) continue;
    ++observable;
    const double truth = robot.hidden_backlash_rad()[wire_of(k)];
    EXPECT_NEAR(b.value_rad[k], truth, 4.0 * b.std_rad[k])
        << calibration::kParamNames[kBacklashJointParams[k]];
    EXPECT_LT(b.std_rad[k], backlash.wear_threshold_rad) << calibration::kParamNames[kBacklashJointParams[k]];
    const bool worn = std::find(b.worn.begin(), b.worn.end(), k) != b.worn.end();
    EXPECT_EQ(worn, calibration::is_worn(b.value_rad[k], b.std_rad[k], backlash.wear_threshold_rad));
  }
  EXPECT_GE(observable, 10);
  // Published offsets: the hidden ones in the working stance's state (upright; as the estimator, the
  // head at the working stance's pitch).
  const auto sensitivity = calibration::task_sensitivity(rig.setup, settings.feet, kinematics::CameraId::kTop,
                                                         robot.hidden_parameters_rad(), {1.0});
  for (int k = 0; k < kNumBacklashJoints; ++k) {
    const int p = kBacklashJointParams[k];
    const double truth = robot.hidden_parameters_rad()[p] -
                         robot.backlash_reading_error_rad(wire_of(k), backlash.working_approach[k], 0.0, 0.0,
                                                          sensitivity.head_pitch_rad[0]);
    EXPECT_NEAR(result.estimate_rad[p], truth, 4.0 * result.std_rad[p] + 0.01 * kDeg)
        << calibration::kParamNames[p];
  }
  bool named = b.worn.empty();
  for (const auto& reason : result.verdict.reasons) named = named || reason.rfind("worn: ", 0) == 0;
  EXPECT_TRUE(named);
  ASSERT_EQ(b.opposite_shift_m.size(), 2u);
  EXPECT_GT(b.opposite_shift_m[1], b.opposite_shift_m[0]);
}

// Observability: from one approach direction only the joints whose gravity load changes sign between
// poses (rolls, ankle pitch with the torso's tilt) cross their play; the unloaded yaw joints and the
// knees (always loaded one way) need both directions; the planner's count of observable joints does
// not fall as it adds revisits.
TEST(Backlash, OnlySamplesFromBothSidesMakeAJointsPlayObservable) {
  Rig rig;
  const auto settings = calibration::load_default_settings();
  const auto backlash = calibration::default_backlash_settings();
  const calibration::MeasurementModel model(rig.setup.model, settings.feet);
  std::vector<pose_planning::CalibrationPose> poses;
  for (const auto& p : calibration::default_calibration_poses()) poses.push_back({p.stance, p.camera});
  const calibration::SampleSet nominal = pose_planning::nominal_samples(rig.setup, settings, poses);
  std::vector<calibration::BacklashVector> below, both;
  for (const auto& s : nominal.samples) {
    const auto k = calibration::sample_kinematics(s, "test");
    below.push_back(calibration::sample_sides(model, k, +1, {}, backlash));
    both.push_back(below.back());
    both.push_back(calibration::sample_sides(model, k, -1, {}, backlash));
  }
  const auto one_side = calibration::observable_backlash(below, backlash);
  for (int k : {0, 3, 8, 11}) EXPECT_FALSE(one_side[k]) << calibration::kParamNames[kBacklashJointParams[k]];
  EXPECT_TRUE(one_side[1]);  // LHipRoll: the torso rolls both ways
  const auto mask = calibration::observable_backlash(both, backlash);
  EXPECT_TRUE(mask[0]);   // HipYawPitch
  EXPECT_TRUE(mask[3]);   // LKneePitch
  EXPECT_TRUE(mask[8]);   // RKneePitch
  EXPECT_TRUE(mask[11]);  // HeadYaw

  const pose_planning::BacklashPlan plan =
      pose_planning::plan_backlash_revisits(rig.setup, settings, backlash, poses, 6);
  ASSERT_EQ(plan.observable_after.size(), 6u);
  for (std::size_t i = 1; i < plan.observable_after.size(); ++i)
    EXPECT_GE(plan.observable_after[i], plan.observable_after[i - 1]);
  EXPECT_TRUE(plan.observable[11]);
  EXPECT_LT(plan.bound_rad[11], backlash.wear_threshold_rad / 3.0);
  const auto planned =
      pose_planning::with_backlash_revisits(std::vector<pose_planning::PlannedPose>(poses.size()), plan);
  ASSERT_EQ(planned.size(), poses.size() + 6);
  EXPECT_EQ(planned.back().approach_sign, -1);
  EXPECT_EQ(planned.front().approach_sign, 1);
}

}  // namespace
}  // namespace naoloop
