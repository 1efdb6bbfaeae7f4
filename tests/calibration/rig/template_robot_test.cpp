// The simulated robot in the template: it obeys pose commands with its speed limits, keeps both
// feet in the template, and its readings carry the hidden offsets (checked through the solver).
#include "calibration/rig/template_robot.h"

#include <gtest/gtest.h>

#include <cmath>

#include "calibration/core/calibrator.h"
#include "calibration/core/settings.h"
#include "calibration/core/synthetic.h"
#include "platform/kinematics/stance_ik.h"

namespace naoloop::rig {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct Rig {
  calibration::CalibrationSetup setup = calibration::CalibrationSetup::load_default();
  kinematics::FeetPlacement feet;
};

std::array<double, robot::kNumJoints> targets_for(const Rig& rig, const TemplateRobot& robot,
                                                  const kinematics::StancePose& pose) {
  auto targets = robot.standing_targets();
  const auto stance = kinematics::solve_stance(rig.setup.model, rig.feet, pose);
  for (const auto& [name, angle] : stance.joint_angles_rad()) {
    if (auto i = robot::joint_index(name)) targets[*i] = angle;
  }
  return targets;
}

// Steps until the robot has settled; returns the simulated seconds it took.
double settle(TemplateRobot& robot, double max_s = 20.0) {
  double t = 0.0;
  robot.step(0.01);
  while (robot.moving() && t < max_s) {
    robot.step(0.01);
    t += 0.01;
  }
  return t;
}

TEST(TemplateRobot, MovesAtItsSpeedLimitSettlesAndKeepsBothFeetInTheTemplate) {
  Rig rig;
  TemplateRobotOptions options;
  TemplateRobot robot(rig.setup.model, rig.feet, 3, options);
  EXPECT_LT(robot.loop_residual(), 1e-9);
  kinematics::StancePose pose;
  pose.torso_roll_rad = 10 * kDeg;
  pose.torso_pitch_rad = 20 * kDeg;
  pose.head_pitch_rad = 20 * kDeg;
  const auto targets = targets_for(rig, robot, pose);
  double largest_move = 0.0;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    largest_move = std::max(largest_move, std::abs(targets[i] - robot.standing_targets()[i]));
  }
  robot.command(targets);
  robot.step(0.01);
  EXPECT_TRUE(robot.moving());
  const double took_s = settle(robot);
  EXPECT_FALSE(robot.moving());
  EXPECT_GE(took_s, largest_move / options.leg_speed_rad_s);
  EXPECT_LE(took_s, largest_move / options.head_speed_rad_s * 2 + options.settle_time_s + 0.1 +
                        largest_move / options.leg_speed_rad_s);
  EXPECT_LT(robot.loop_residual(), 1e-9);
  // The torso leans as commanded (to within the hidden offsets' effect).
  const Eigen::Vector2d rp = kinematics::roll_pitch_from_up(robot.torso_in_feet().rotation);
  EXPECT_NEAR(rp(0), 10 * kDeg, 4 * kDeg);
  EXPECT_NEAR(rp(1), 20 * kDeg, 4 * kDeg);
}

TEST(TemplateRobot, JointReadingsAreQuantisedToTheTwelveBitEncoder) {
  Rig rig;
  TemplateRobot robot(rig.setup.model, rig.feet, 5);
  const double step = 2.0 * M_PI / 4096.0;
  for (int cycle = 0; cycle < 5; ++cycle) {
    robot.step(0.01);
    for (double q : robot.read_joints().position_rad) EXPECT_NEAR(std::remainder(q, step), 0.0, 1e-12);
  }
}

TEST(TemplateRobot, SameSeedSameRobotDifferentSeedDifferentRobot) {
  Rig rig;
  TemplateRobot a(rig.setup.model, rig.feet, 7), b(rig.setup.model, rig.feet, 7),
      c(rig.setup.model, rig.feet, 8);
  EXPECT_EQ(a.hidden_parameters_rad(), b.hidden_parameters_rad());
  EXPECT_NE(a.hidden_parameters_rad(), c.hidden_parameters_rad());
  EXPECT_EQ(a.read_joints().position_rad, b.read_joints().position_rad);
  for (double v : a.hidden_parameters_rad()) EXPECT_LE(std::abs(v), 3.0 * kDeg);
}

// A robot whose readings err by its backlash only (0.2 deg, the approach direction alone).
TemplateRobotOptions backlash_only() {
  TemplateRobotOptions options;
  options.backlash_rad = 0.2 * kDeg;
  options.backlash_load_weight = 0.0;
  options.noise.encoder_noise_rad = 0.0;
  options.noise.encoder_resolution_rad = 1e-9;
  return options;
}

// Commands HeadYaw to yaw_rad (the rest as in `targets`) and waits until the robot has settled.
void move_head_yaw_and_settle(TemplateRobot& robot, std::array<double, robot::kNumJoints>& targets,
                              double yaw_rad) {
  targets[robot::index(robot::Joint::kHeadYaw)] = yaw_rad;
  robot.command(targets);
  settle(robot);
}

TEST(TemplateRobot, BacklashDependsOnTheApproachDirection) {
  Rig rig;
  const TemplateRobotOptions options = backlash_only();
  TemplateRobot robot(rig.setup.model, rig.feet, 4, options);
  const std::size_t yaw = robot::index(robot::Joint::kHeadYaw);
  auto targets = robot.standing_targets();
  move_head_yaw_and_settle(robot, targets, 0.2);
  move_head_yaw_and_settle(robot, targets, 0.1);  // approach 0.1 from above
  const double from_above = robot.read_joints().position_rad[yaw];
  move_head_yaw_and_settle(robot, targets, 0.0);
  move_head_yaw_and_settle(robot, targets, 0.1);  // approach 0.1 from below
  const double from_below = robot.read_joints().position_rad[yaw];
  EXPECT_NEAR(from_below - from_above, 2 * robot.hidden_backlash_rad()[yaw], 1e-9);
}

TEST(TemplateRobot, AnApproachPointIsPassedWithoutSettlingAndLeavesTheBacklashOnItsSide) {
  Rig rig;
  const TemplateRobotOptions options = backlash_only();
  TemplateRobot robot(rig.setup.model, rig.feet, 4, options);
  const std::size_t yaw = robot::index(robot::Joint::kHeadYaw);
  auto targets = robot.standing_targets();
  move_head_yaw_and_settle(robot, targets, 0.2);
  move_head_yaw_and_settle(robot, targets, 0.0);  // settle at 0 coming from above
  move_head_yaw_and_settle(robot, targets, 0.1);
  const double from_below_straight = robot.read_joints().position_rad[yaw];
  move_head_yaw_and_settle(robot, targets, 0.2);
  // From 0.2 down to 0.1, but through 0.1 - 0.035: it arrives from below, in one settle.
  std::array<double, robot::kNumJoints> approach{};
  approach[yaw] = 0.035;
  targets[yaw] = 0.1;
  robot.command(targets, approach);
  double lowest = 1.0, t = 0.0;
  robot.step(0.01);
  while (robot.moving() && t < 20.0) {
    lowest = std::min(lowest, robot.read_joints().position_rad[yaw]);
    robot.step(0.01);
    t += 0.01;
  }
  EXPECT_NEAR(lowest, 0.1 - 0.035, 0.2 * kDeg + 1e-9);  // the reading: within the backlash
  // (0.135 + 0.035) rad at 1.2 rad/s, then one settle of 0.5 s.
  EXPECT_NEAR(t, 0.17 / 1.2 + options.settle_time_s, 0.03);
  EXPECT_NEAR(robot.read_joints().position_rad[yaw], from_below_straight, 1e-9);
}

TEST(TemplateRobot, EachJointHasItsOwnSeededBacklashAroundTheTypicalSize) {
  Rig rig;
  TemplateRobotOptions options;
  options.backlash_rad = 0.15 * kDeg;
  const TemplateRobot a(rig.setup.model, rig.feet, 7, options), b(rig.setup.model, rig.feet, 7, options),
      c(rig.setup.model, rig.feet, 8, options);
  EXPECT_EQ(a.hidden_backlash_rad(), b.hidden_backlash_rad());
  EXPECT_NE(a.hidden_backlash_rad(), c.hidden_backlash_rad());
  double lo = 1.0, hi = 0.0;
  for (std::size_t j = robot::index(robot::Joint::kLHipYawPitch);
       j <= robot::index(robot::Joint::kRAnkleRoll); ++j) {
    const double v = a.hidden_backlash_rad()[j];
    EXPECT_GE(v, (1.0 - options.backlash_spread) * options.backlash_rad - 1e-12);
    EXPECT_LE(v, (1.0 + options.backlash_spread) * options.backlash_rad + 1e-12);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  EXPECT_GT(hi - lo, 0.3 * options.backlash_rad);  // the joints differ
  EXPECT_EQ(a.hidden_backlash_rad()[robot::index(robot::Joint::kLShoulderPitch)], 0.0);
  // The same robot without backlash draws the same offsets: the play has its own stream of the seed.
  options.backlash_rad = 0.0;
  const TemplateRobot d(rig.setup.model, rig.feet, 7, options);
  EXPECT_EQ(a.hidden_parameters_rad(), d.hidden_parameters_rad());
}

// Samples the way the station takes them: settled robot, measured angles and inertial reading, and
// the marker's corners seen by the true camera (exact projection plus noise; images come elsewhere).
calibration::SampleSet capture(const Rig& rig, TemplateRobot& robot, double pixel_noise_px) {
  std::mt19937 rng(9);
  std::normal_distribution<double> noise(0.0, pixel_noise_px);
  calibration::SampleSet set;
  set.robot_id = "sim";
  int index = 0;
  for (const auto& pose : calibration::default_calibration_poses()) {
    robot.command(targets_for(rig, robot, pose.stance));
    settle(robot);
    const auto joints = robot.read_joints();
    const auto imu = robot.read_inertial();
    calibration::CalibrationSample sample;
    sample.id = "s" + std::to_string(index++);
    sample.camera = pose.camera;
    for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
      sample.joint_angles_rad[std::string(robot::kJointNames[i])] = joints.position_rad[i];
    }
    sample.inertial = calibration::InertialAngles{imu.torso_roll_rad, imu.torso_pitch_rad};
    const auto camera_id = kinematics::camera_from_name(pose.camera);
    const auto& intrinsics = rig.setup.cameras.at(pose.camera);
    const kinematics::Transformd feet_to_optical = robot.optical_in_feet(camera_id).inverse();
    const auto corners = rig.setup.board.corners_in_feet();
    for (std::size_t id = 0; id < corners.size(); ++id) {
      const Eigen::Vector3d p = feet_to_optical * corners[id];
      if (p.z() <= 0) continue;
      Eigen::Vector2d uv = intrinsics.project(p);
      uv += Eigen::Vector2d(noise(rng), noise(rng));
      if (!intrinsics.inside_image(uv, 2.0)) continue;
      sample.corners.push_back({static_cast<int>(id), uv});
    }
    set.samples.push_back(sample);
  }
  return set;
}

TEST(TemplateRobot, ItsReadingsCarryTheHiddenOffsetsTheSolverRecovers) {
  Rig rig;
  TemplateRobotOptions options;
  options.backlash_rad = 0.0;
  options.noise.encoder_noise_rad = 0.0;
  options.noise.encoder_resolution_rad = 1e-9;
  options.noise.imu_angle_noise_rad = 0.0;
  TemplateRobot robot(rig.setup.model, rig.feet, 21, options);
  const auto samples = capture(rig, robot, 0.0);
  calibration::CalibrationSettings settings = calibration::load_default_settings();
  const auto result = calibration::calibrate(rig.setup, samples, settings);
  ASSERT_TRUE(result.converged);
  for (int p = 0; p < calibration::kNumParams; ++p) {
    if (!result.enabled[p]) continue;
    EXPECT_NEAR(result.estimate_rad[p], robot.hidden_parameters_rad()[p], 0.01 * kDeg)
        << calibration::kParamNames[p];
  }
}

// With encoder quantisation, encoder, inertial and pixel noise (no backlash: taking samples with one
// approach direction per joint is the station's job), every estimate lies within 4 of its reported
// standard deviations of the hidden truth.
TEST(TemplateRobot, WithNoiseEveryEstimateIsWithinItsUncertaintyOfTheTruth) {
  Rig rig;
  TemplateRobotOptions options;
  options.backlash_rad = 0.0;
  TemplateRobot robot(rig.setup.model, rig.feet, 22, options);
  const auto samples = capture(rig, robot, 0.3);
  const auto result = calibration::calibrate(rig.setup, samples, calibration::load_default_settings());
  ASSERT_TRUE(result.converged);
  for (int p = 0; p < calibration::kNumParams; ++p) {
    if (!result.enabled[p]) continue;
    EXPECT_NEAR(result.estimate_rad[p], robot.hidden_parameters_rad()[p],
                4.0 * result.std_rad[p] + 0.02 * kDeg)
        << calibration::kParamNames[p];
    EXPECT_LT(result.std_rad[p], 0.5 * kDeg) << calibration::kParamNames[p];
  }
}

}  // namespace
}  // namespace naoloop::rig
