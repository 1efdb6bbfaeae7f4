// Behaviour of the simulated NAO: standing, falling, pushes, reproducibility, servo speed limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "physics_test_support.h"
#include "platform/util/input_error.h"

namespace naoloop::physics {
namespace {

using testing::cycles_for;
using testing::hold;
using testing::test_config;
using testing::torso_tilt_rad;

double fsr_total_kg(const SensorFrame& frame) {
  double total = 0.0;
  for (double kg : frame.fsr_kg) total += kg;
  return total;
}

TEST(PhysicsRobot, StandsForTenSecondsAtFullStiffness) {
  const PhysicsConfig config = test_config();
  PhysicsRobot robot(config);
  robot.set_command(hold(robot::standing_pose_rad(), 1.0));
  double max_tilt_rad = 0.0;
  for (int k = 0; k < cycles_for(config, 10.0); ++k) {
    robot.step_cycle();
    const GroundTruth truth = robot.ground_truth();
    ASSERT_FALSE(truth.fallen) << "fell at cycle " << k;
    max_tilt_rad = std::max(max_tilt_rad, torso_tilt_rad(truth));
  }
  const GroundTruth truth = robot.ground_truth();
  const SensorFrame frame = robot.sensors();
  EXPECT_LT(max_tilt_rad, 5.0 * M_PI / 180.0);
  EXPECT_LT(std::abs(truth.left_sole_height_m), 0.002);
  EXPECT_LT(std::abs(truth.right_sole_height_m), 0.002);
  EXPECT_NEAR(fsr_total_kg(frame), robot.total_mass_kg(), 0.05 * robot.total_mass_kg());
  // Upright at rest: the accelerometer sees gravity along the torso's z, the angles are small.
  EXPECT_NEAR(frame.accel_m_s2[2], kGravityM_S2, 0.3);
  EXPECT_LT(std::abs(frame.torso_roll_rad), 0.05);
  EXPECT_LT(std::abs(frame.torso_pitch_rad), 0.08);
  EXPECT_NEAR(frame.time_s, 10.0, config.cycle_s);
}

TEST(PhysicsRobot, FallsWithoutStiffness) {
  const PhysicsConfig config = test_config();
  PhysicsRobot robot(config);
  robot.set_command(hold(robot::standing_pose_rad(), 0.0));
  bool fallen = false;
  for (int k = 0; k < cycles_for(config, 4.0) && !fallen; ++k) {
    robot.step_cycle();
    fallen = robot.ground_truth().fallen;
  }
  EXPECT_TRUE(fallen);
  // It comes to rest on its collision shapes, above the floor, not through it.
  for (int k = 0; k < cycles_for(config, 3.0); ++k) robot.step_cycle();
  const GroundTruth truth = robot.ground_truth();
  EXPECT_TRUE(truth.fallen);
  EXPECT_GT(truth.torso_in_world.translation().z(), 0.03);
  EXPECT_GT(truth.com_in_world.z(), 0.02);
  EXPECT_LT(robot.true_joint_velocities_rad_s()[robot::index(robot::Joint::kLKneePitch)], 1.0);
}

// Pushes the standing robot forward at the torso for 0.1 s and reports whether it fell within 3 s.
bool falls_after_push(double force_n) {
  const PhysicsConfig config = test_config();
  PhysicsRobot robot(config);
  robot.set_command(hold(robot::standing_pose_rad(), 1.0));
  for (int k = 0; k < cycles_for(config, 0.5); ++k) robot.step_cycle();
  robot.push("torso", Eigen::Vector3d(force_n, 0.0, 0.0), 0.1);
  for (int k = 0; k < cycles_for(config, 3.0); ++k) {
    robot.step_cycle();
    if (robot.ground_truth().fallen) return true;
  }
  return false;
}

TEST(PhysicsRobot, ASmallPushIsWithstoodAndALargeOneFellsIt) {
  EXPECT_FALSE(falls_after_push(5.0));
  EXPECT_TRUE(falls_after_push(60.0));
}

TEST(PhysicsRobot, PushOnAnUnknownBodyIsAnInputError) {
  PhysicsRobot robot(test_config());
  EXPECT_THROW(robot.push("Tail", Eigen::Vector3d(1, 0, 0), 0.1), util::InputError);
}

std::vector<SensorFrame> run_waving(std::uint64_t seed) {
  PhysicsConfig config = test_config();
  config.seed = seed;
  PhysicsRobot robot(config);
  std::vector<SensorFrame> frames{robot.sensors()};
  for (int k = 0; k < 150; ++k) {
    JointArray target = robot::standing_pose_rad();
    target[robot::index(robot::Joint::kLShoulderPitch)] += 0.8 * std::sin(0.1 * k);
    target[robot::index(robot::Joint::kHeadYaw)] = 0.5 * std::sin(0.05 * k);
    robot.set_command(hold(target, 1.0));
    robot.step_cycle();
    frames.push_back(robot.sensors());
  }
  return frames;
}

bool identical(const SensorFrame& a, const SensorFrame& b) {
  return a.cycle == b.cycle && a.time_s == b.time_s && a.position_rad == b.position_rad &&
         a.stiffness == b.stiffness && a.current_a == b.current_a && a.temperature_c == b.temperature_c &&
         a.gyro_rad_s == b.gyro_rad_s && a.accel_m_s2 == b.accel_m_s2 &&
         a.torso_roll_rad == b.torso_roll_rad && a.torso_pitch_rad == b.torso_pitch_rad &&
         a.fsr_kg == b.fsr_kg;
}

TEST(PhysicsRobot, SameSeedAndCommandsGiveIdenticalFrames) {
  const std::vector<SensorFrame> first = run_waving(7);
  const std::vector<SensorFrame> second = run_waving(7);
  const std::vector<SensorFrame> other = run_waving(8);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t k = 0; k < first.size(); ++k) ASSERT_TRUE(identical(first[k], second[k])) << "frame " << k;
  bool differs = false;
  for (std::size_t k = 0; k < first.size(); ++k) differs = differs || !identical(first[k], other[k]);
  EXPECT_TRUE(differs) << "another seed must give other noise";
}

TEST(PhysicsRobot, SpeedLimitBoundsJointVelocity) {
  const PhysicsConfig config = test_config();
  PhysicsRobot robot(config);
  JointArray target = robot::standing_pose_rad();
  const std::array<robot::Joint, 3> joints = {robot::Joint::kHeadYaw, robot::Joint::kLShoulderPitch,
                                              robot::Joint::kRElbowYaw};
  target[robot::index(joints[0])] = 2.0;
  target[robot::index(joints[1])] = -1.0;
  target[robot::index(joints[2])] = 1.5;
  robot.set_command(hold(target, 1.0));
  std::array<double, 3> fastest{};
  for (int k = 0; k < cycles_for(config, 1.0); ++k) {
    robot.step_cycle();
    const JointArray v = robot.true_joint_velocities_rad_s();
    for (std::size_t j = 0; j < joints.size(); ++j) {
      fastest[j] = std::max(fastest[j], std::abs(v[robot::index(joints[j])]));
    }
  }
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const double limit = robot.servo_parameters().of(joints[j]).speed_limit_rad_s;
    EXPECT_LE(fastest[j], 1.02 * limit) << robot::name(joints[j]);
    EXPECT_GT(fastest[j], 0.5 * limit) << robot::name(joints[j]) << " must actually move fast";
  }
  // And the joints got there.
  const JointArray q = robot.true_joint_positions_rad();
  EXPECT_NEAR(q[robot::index(joints[0])], 2.0, 0.1);
}

TEST(PhysicsRobot, RightHipYawPitchFollowsTheOneMotor) {
  const PhysicsConfig config = test_config();
  PhysicsRobot robot(config);
  JointArray target = robot::standing_pose_rad();
  double worst = 0.0;
  for (int k = 0; k < cycles_for(config, 1.0); ++k) {
    target[robot::index(robot::Joint::kLHipYawPitch)] = -0.2 * std::min(1.0, k / 50.0);
    robot.set_command(hold(target, 1.0));
    robot.step_cycle();
    worst = std::max(worst, std::abs(robot.hip_yaw_pitch_mismatch_rad()));
  }
  EXPECT_LT(worst, 0.01);
  EXPECT_NEAR(robot.true_joint_positions_rad()[robot::index(robot::Joint::kLHipYawPitch)], -0.2, 0.05);
}

TEST(PhysicsRobot, ResetOnAnInclinedFloorPutsBothSolesOnIt) {
  PhysicsConfig config = test_config();
  config.floor_pitch_deg = 5.0;
  PhysicsRobot robot(config);
  const GroundTruth truth = robot.ground_truth();
  EXPECT_LT(std::abs(truth.left_sole_height_m), 0.002);
  EXPECT_LT(std::abs(truth.right_sole_height_m), 0.002);
  // Uphill along +x: the torso leans back with the floor (negative pitch), and AngleY says so.
  const double true_pitch_rad = std::asin(truth.torso_in_world.linear()(0, 2));
  EXPECT_LT(true_pitch_rad, -4.0 * M_PI / 180.0);
  EXPECT_NEAR(robot.sensors().torso_pitch_rad, true_pitch_rad, 0.02);
}

TEST(PhysicsRobot, BadConfigIsAnInputError) {
  PhysicsConfig config = test_config();
  config.cycle_s = 0.011;  // not a multiple of 2 ms
  EXPECT_THROW(PhysicsRobot{config}, util::InputError);
}

}  // namespace
}  // namespace naoloop::physics

namespace naoloop::physics {
namespace {

TEST(PhysicsRobot, CommandsThatAreNotNumbersKeepThePreviousOneAndTheRobotStands) {
  const PhysicsConfig config = testing::test_config();
  PhysicsRobot robot(config);
  JointCommandFrame command = testing::hold(robot::standing_pose_rad(), 1.0);
  command.position_rad[robot::index(robot::Joint::kLKneePitch)] = std::nan("");
  command.stiffness[robot::index(robot::Joint::kRKneePitch)] = std::numeric_limits<double>::infinity();
  command.position_rad[robot::index(robot::Joint::kHeadYaw)] = 50.0;  // beyond the range: clamped
  robot.set_command(command);
  for (int k = 0; k < testing::cycles_for(config, 2.0); ++k) robot.step_cycle();
  EXPECT_FALSE(robot.ground_truth().fallen);
  const JointArray q = robot.true_joint_positions_rad();
  EXPECT_NEAR(q[robot::index(robot::Joint::kLKneePitch)], 0.70, 0.05);
  EXPECT_NEAR(q[robot::index(robot::Joint::kHeadYaw)], robot.joint_range_rad("HeadYaw").second, 0.05);
}

}  // namespace
}  // namespace naoloop::physics

namespace naoloop::physics {
namespace {

using robot::index;
using robot::Joint;

double foot_total_kg(const SensorFrame& frame, int foot) {
  double total = 0.0;
  for (int k = 0; k < 4; ++k) total += frame.fsr_kg[4 * foot + k];
  return total;
}

// Holds `pose` for `seconds` after reset and returns the last frame.
SensorFrame frame_after(PhysicsRobot& robot, const JointArray& pose, double seconds) {
  robot.set_command(testing::hold(pose, 1.0));
  for (int k = 0; k < testing::cycles_for(robot.config(), seconds); ++k) robot.step_cycle();
  return robot.sensors();
}

TEST(PhysicsRobot, FootPressureFollowsTheWeightInLolaOrder) {
  PhysicsRobot robot(testing::test_config());
  const SensorFrame level = robot.sensors();
  EXPECT_NEAR(foot_total_kg(level, 0), foot_total_kg(level, 1), 0.1);
  // Hips rolled right with the ankles compensating: the torso moves over the left foot.
  JointArray shifted = robot::standing_pose_rad();
  for (Joint hip : {Joint::kLHipRoll, Joint::kRHipRoll}) shifted[index(hip)] = -0.15;
  for (Joint ankle : {Joint::kLAnkleRoll, Joint::kRAnkleRoll}) shifted[index(ankle)] = 0.15;
  const SensorFrame left = frame_after(robot, shifted, 1.5);
  EXPECT_GT(foot_total_kg(left, 0), foot_total_kg(left, 1) + 0.5);
  // Ankles pitched toes-up relative to the shins (more negative): the body leans forward onto the toes.
  robot.reset(robot::standing_pose_rad());
  JointArray forward = robot::standing_pose_rad();
  for (Joint ankle : {Joint::kLAnklePitch, Joint::kRAnklePitch}) forward[index(ankle)] -= 0.12;
  const SensorFrame front = frame_after(robot, forward, 1.5);
  const double front_kg = front.fsr_kg[0] + front.fsr_kg[1] + front.fsr_kg[4] + front.fsr_kg[5];
  const double rear_kg = front.fsr_kg[2] + front.fsr_kg[3] + front.fsr_kg[6] + front.fsr_kg[7];
  EXPECT_GT(front_kg, rear_kg);
  EXPECT_GT(front.torso_pitch_rad, 0.05);
}

TEST(PhysicsRobot, EncodersReadTwelveBitCountsNearTheTruth) {
  PhysicsConfig config = testing::test_config();
  config.sensor_noise = false;
  PhysicsRobot robot(config);
  robot.step_cycle();
  const double count_rad = 2.0 * M_PI / 4096.0;
  const JointArray truth = robot.true_joint_positions_rad();
  const SensorFrame frame = robot.sensors();
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
    EXPECT_NEAR(frame.position_rad[i] / count_rad, std::round(frame.position_rad[i] / count_rad), 1e-9);
    EXPECT_LE(std::abs(frame.position_rad[i] - truth[i]), 0.5 * count_rad + 1e-12) << robot::kJointNames[i];
  }
}

TEST(PhysicsRobot, MotorCurrentAndTemperatureFollowTheLoad) {
  PhysicsRobot robot(testing::test_config());
  const SensorFrame frame = frame_after(robot, robot::standing_pose_rad(), 3.0);
  const double ambient_c = robot.servo_parameters().temperature.ambient_c;
  // The knees carry the body; the head yaw carries nothing.
  EXPECT_GT(frame.current_a[index(Joint::kLKneePitch)], 0.2);
  EXPECT_LT(frame.current_a[index(Joint::kHeadYaw)], 0.05);
  EXPECT_GT(frame.temperature_c[index(Joint::kLKneePitch)], ambient_c);
  EXPECT_GT(frame.temperature_c[index(Joint::kLKneePitch)], frame.temperature_c[index(Joint::kHeadYaw)]);
  EXPECT_EQ(frame.stiffness[index(Joint::kLKneePitch)], 1.0);
}

TEST(PhysicsRobot, RunsTheReportsHundredHertzCycle) {
  PhysicsConfig config = testing::test_config();
  config.cycle_s = 0.01;
  PhysicsRobot robot(config);
  robot.set_command(testing::hold(robot::standing_pose_rad(), 1.0));
  for (int k = 0; k < 300; ++k) robot.step_cycle();
  EXPECT_FALSE(robot.ground_truth().fallen);
  EXPECT_EQ(robot.sensors().cycle, 300u);
  EXPECT_NEAR(robot.sensors().time_s, 3.0, 1e-9);
}

}  // namespace
}  // namespace naoloop::physics
