// The one safety path (services/robot/sensing/joint_safety.h), cycle by cycle at LoLA's 12 ms.
#include "robot/sensing/joint_safety.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace naoloop::sensing {
namespace {

using robot::index;
using robot::Joint;

constexpr double kCycleS = 0.012;
const SafetyParameters kParams{};  // hold 0.3 s, crouch 1.0 s, ramp 1.0 s, 4 rad/s, 2 /s

JointTargets standing(double stiffness = 1.0) {
  JointTargets t;
  t.position_rad = robot::standing_pose_rad();
  t.stiffness.fill(stiffness);
  return t;
}

int cycles(double s) { return static_cast<int>(std::lround(s / kCycleS)); }

double max_stiffness(const JointTargets& t) {
  double m = 0.0;
  for (double s : t.stiffness) m = std::max(m, s);
  return m;
}

TEST(JointSafety, HoldsTheInitialPoseAndStiffnessUntilTheFirstCommand) {
  JointSafety safety(kParams, kCycleS, standing(0.0));
  for (int k = 0; k < 500; ++k) {
    const auto& out = safety.step(std::nullopt);
    EXPECT_EQ(out.position_rad, robot::standing_pose_rad());
    EXPECT_EQ(max_stiffness(out), 0.0);
  }
  EXPECT_EQ(safety.state(), SafetyState::kWaitingForFirst);
}

TEST(JointSafety, RampsStiffnessUpAtItsRateFromARobotThatStartsLimp) {
  JointSafety safety(kParams, kCycleS, standing(0.0));
  const JointTargets command = standing(1.0);
  // 2 per second: 0.024 per cycle, so full stiffness after ceil(1 / 0.024) = 42 cycles.
  for (int k = 1; k <= 42; ++k) {
    const auto& out = safety.step(command);
    EXPECT_NEAR(out.stiffness[0], std::min(1.0, 0.024 * k), 1e-9) << "cycle " << k;
  }
  EXPECT_DOUBLE_EQ(safety.output().stiffness[0], 1.0);
}

TEST(JointSafety, ClampsTargetsToTheJointLimitsAndNonFiniteOnesToThePreviousTarget) {
  JointSafety safety(kParams, kCycleS, standing());
  JointTargets command = standing();
  command.position_rad[index(Joint::kHeadPitch)] = 3.0;  // limit 0.514872
  command.position_rad[index(Joint::kHeadYaw)] = std::numeric_limits<double>::quiet_NaN();
  command.stiffness[3] = 7.0;
  for (int k = 0; k < 200; ++k) safety.step(command);
  EXPECT_NEAR(safety.output().position_rad[index(Joint::kHeadPitch)], 0.514872, 1e-12);
  EXPECT_EQ(safety.output().position_rad[index(Joint::kHeadYaw)], 0.0);
  EXPECT_EQ(safety.output().stiffness[3], 1.0);
  EXPECT_GT(safety.clamped_cycles(), 0u);
}

TEST(JointSafety, LimitsEachJointsSpeedPerCycle) {
  JointSafety safety(kParams, kCycleS, standing());
  JointTargets command = standing();
  const std::size_t yaw = index(Joint::kHeadYaw);
  command.position_rad[yaw] = 2.0;
  // 4 rad/s x 12 ms = 0.048 rad per cycle: 2.0 rad takes 42 cycles (41 x 0.048 = 1.968).
  for (int k = 1; k <= 41; ++k) {
    safety.step(command);
    EXPECT_NEAR(safety.output().position_rad[yaw], 0.048 * k, 1e-9) << "cycle " << k;
  }
  safety.step(command);
  EXPECT_DOUBLE_EQ(safety.output().position_rad[yaw], 2.0);
  EXPECT_EQ(safety.speed_limited_cycles(), 41u);
}

TEST(JointSafety, AMissingCommandHoldsThenCrouchesThenRemovesStiffnessOnWholeCycles) {
  JointSafety safety(kParams, kCycleS, standing());
  const JointTargets command = standing();
  for (int k = 0; k < 10; ++k) safety.step(command);
  const auto crouch = crouch_pose_rad();
  const std::size_t knee = index(Joint::kLKneePitch);
  // 12 ms does not divide 1 s: crouching while t <= 1.0 s (83 cycles), ramping while it is below
  // 2.0 s (83 cycles), limp from the cycle at 2.004 s on.
  const int hold = cycles(0.3), crouch_cycles = 83, ramp = 83;
  int k = 0;
  for (; k < hold; ++k) {
    const auto& out = safety.step(std::nullopt);
    ASSERT_EQ(safety.state(), SafetyState::kHolding) << "cycle " << k + 1;
    EXPECT_EQ(out.position_rad, command.position_rad);
    EXPECT_EQ(max_stiffness(out), 1.0);
  }
  double previous_knee = command.position_rad[knee];
  for (; k < hold + crouch_cycles; ++k) {
    const auto& out = safety.step(std::nullopt);
    ASSERT_EQ(safety.state(), SafetyState::kCrouching) << "cycle " << k + 1;
    EXPECT_GT(out.position_rad[knee], previous_knee);  // bending, at full stiffness
    previous_knee = out.position_rad[knee];
    EXPECT_EQ(max_stiffness(out), 1.0);
  }
  EXPECT_NEAR(safety.output().position_rad[knee], crouch[knee], 0.01);
  double previous_stiffness = 1.0;
  for (; k < hold + crouch_cycles + ramp; ++k) {
    const auto& out = safety.step(std::nullopt);
    ASSERT_EQ(safety.state(), SafetyState::kRamping) << "cycle " << k + 1;
    EXPECT_LT(max_stiffness(out), previous_stiffness);
    previous_stiffness = max_stiffness(out);
    EXPECT_EQ(out.position_rad, crouch);
  }
  safety.step(std::nullopt);
  EXPECT_EQ(safety.state(), SafetyState::kLimp);
  EXPECT_EQ(max_stiffness(safety.output()), 0.0);
  for (int i = 0; i < 100; ++i) safety.step(std::nullopt);
  EXPECT_EQ(safety.state(), SafetyState::kLimp);
}

TEST(JointSafety, ACommandDuringTheCrouchIsFollowedAgainAtTheSpeedLimit) {
  JointSafety safety(kParams, kCycleS, standing());
  const JointTargets command = standing();
  safety.step(command);
  for (int k = 0; k < cycles(0.3) + 40; ++k) safety.step(std::nullopt);
  ASSERT_EQ(safety.state(), SafetyState::kCrouching);
  const double knee_before = safety.output().position_rad[index(Joint::kLKneePitch)];
  safety.step(command);
  EXPECT_EQ(safety.state(), SafetyState::kFollowing);
  EXPECT_NEAR(safety.output().position_rad[index(Joint::kLKneePitch)], knee_before - 0.048, 1e-9);
}

TEST(JointSafety, ShutdownCrouchesThenEndsLimpAndIgnoresCommands) {
  JointSafety safety(kParams, kCycleS, standing());
  const JointTargets command = standing();
  safety.step(command);
  safety.begin_shutdown();
  int k = 0;
  while (!safety.shutdown_done() && k < 1000) {
    safety.step(command);  // still arriving: ignored
    ++k;
  }
  EXPECT_EQ(k, 167);  // crouch 1 s, then the ramp 1 s (2.004 s: the first whole cycle); no hold before
  EXPECT_EQ(safety.output().position_rad, crouch_pose_rad());
  EXPECT_EQ(max_stiffness(safety.output()), 0.0);
}

TEST(JointSafety, ShutdownOfARobotThatWasNeverStiffIsDoneAtOnce) {
  JointSafety safety(kParams, kCycleS, standing(0.0));
  safety.begin_shutdown();
  EXPECT_TRUE(safety.shutdown_done());
}

TEST(JointSafety, TheCrouchIsWithinTheJointLimitsAndUpright) {
  const auto q = crouch_pose_rad();
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
    const auto l = robot::joint_limits(static_cast<Joint>(i));
    EXPECT_GE(q[i], l.lower_rad);
    EXPECT_LE(q[i], l.upper_rad);
  }
  EXPECT_NEAR(q[index(Joint::kLHipPitch)] + q[index(Joint::kLKneePitch)] + q[index(Joint::kLAnklePitch)], 0.0,
              1e-12);
}

}  // namespace
}  // namespace naoloop::sensing
