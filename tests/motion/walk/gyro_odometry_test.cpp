// The odometry's heading from the gyro, its steps from the engine.
#include "motion/walk/gyro_odometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace naoloop::walk {
namespace {

constexpr double kDt = 0.01;

TEST(GyroOdometry, TheEnginesStepsGoWhereTheGyroSaysTheTorsoFaces) {
  GyroOdometry odometry;
  // The engine walks 1 m on an arc it turns 1 rad along; the gyro measures half the turn.
  WalkOdometry engine;
  WalkOdometry pose;
  for (int i = 0; i <= 100; ++i) {
    const double turn_rad_s = 1.0, forward_mps = 1.0;
    pose = odometry.update(engine, {0.0, 0.0, 0.5 * turn_rad_s}, 0.0, 0.0, kDt, false);
    engine.x_m += forward_mps * kDt * std::cos(engine.theta_rad);
    engine.y_m += forward_mps * kDt * std::sin(engine.theta_rad);
    engine.theta_rad += turn_rad_s * kDt;
  }
  EXPECT_NEAR(pose.theta_rad, 0.5 * 1.01, 1e-9);  // 101 cycles of the gyro
  // One metre along an arc of 0.5 rad (radius 2 m): a chord of 4 sin(0.25), a quarter radian off x.
  EXPECT_NEAR(std::hypot(pose.x_m, pose.y_m), 4.0 * std::sin(0.25), 0.01);
  EXPECT_NEAR(std::atan2(pose.y_m, pose.x_m), 0.25, 0.01);
}

TEST(GyroOdometry, TheEnginesStepsAreScaledToWhatTheFeetMakeOverTheFloor) {
  GyroOdometryParameters parameters;
  parameters.step_scale = {0.7, 0.5};
  GyroOdometry odometry(parameters);
  // Facing +y (the gyro turned the pose a quarter turn first), the engine steps 1 m forward and
  // 0.4 m left in its own frame.
  odometry.update({}, {0.0, 0.0, M_PI / 2}, 0.0, 0.0, 1.0, false);
  const WalkOdometry pose = odometry.update({1.0, 0.4, 0.0}, {0.0, 0.0, 0.0}, 0.0, 0.0, kDt, false);
  EXPECT_NEAR(pose.x_m, -0.5 * 0.4, 1e-12);  // left of +y is -x
  EXPECT_NEAR(pose.y_m, 0.7 * 1.0, 1e-12);
}

TEST(GyroOdometry, HeldCyclesAndAnEngineStartedAgainMoveNothing) {
  GyroOdometry odometry;
  odometry.update({0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, 0.0, 0.0, kDt, false);
  odometry.update({0.5, 0.0, 0.0}, {0.0, 0.0, 0.0}, 0.0, 0.0, kDt, false);
  // Lying: the engine's pose goes on (it steps in the air), the odometry's does not.
  EXPECT_EQ(odometry.hold({0.9, 0.2, 0.0}).x_m, 0.5);
  EXPECT_EQ(odometry.update({1.0, 0.2, 0.0}, {0.0, 0.0, 0.0}, 0.0, 0.0, kDt, false).x_m, 0.6);
  // A fresh engine starts from zero: no step back.
  odometry.engine_restarted();
  EXPECT_EQ(odometry.update({0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, 0.0, 0.0, kDt, false).x_m, 0.6);
  EXPECT_NEAR(odometry.update({0.1, 0.0, 0.0}, {0.0, 0.0, 0.0}, 0.0, 0.0, kDt, false).x_m, 0.7, 1e-12);
}

TEST(GyroOdometry, TheBiasLearnedStandingIsNotTakenForATurn) {
  GyroOdometry odometry;
  const WalkOdometry still;
  for (int i = 0; i < 2000; ++i) odometry.update(still, {0.0, 0.0, 0.02}, 0.0, 0.0, kDt, true);  // 20 s
  EXPECT_NEAR(odometry.bias_rad_s(), 0.02, 1e-4);
  const double before = odometry.pose().theta_rad;
  for (int i = 0; i < 100; ++i) odometry.update(still, {0.0, 0.0, 0.02}, 0.0, 0.0, kDt, false);
  EXPECT_NEAR(odometry.pose().theta_rad, before, 1e-5);
}

TEST(GyroOdometry, ATiltedTorsosYawRateIsTurnedToTheVertical) {
  GyroOdometry odometry;
  const WalkOdometry still;
  const double roll = 0.3;
  // Turning about the vertical at 1 rad/s, rolled by 0.3 rad: the gyro sees it on its y and z axes.
  odometry.update(still, {0.0, std::sin(roll), std::cos(roll)}, roll, 0.0, 0.1, false);
  EXPECT_NEAR(odometry.pose().theta_rad, 0.1, 1e-12);
}

TEST(GyroOdometry, ANonFiniteReadingLeavesThePose) {
  GyroOdometry odometry;
  WalkOdometry engine;
  odometry.update(engine, {0.0, 0.0, 0.1}, 0.0, 0.0, kDt, false);
  const WalkOdometry before = odometry.pose();
  engine.x_m = NAN;
  odometry.update(engine, {0.0, 0.0, 0.1}, 0.0, 0.0, kDt, false);
  odometry.update({}, {0.0, 0.0, NAN}, 0.0, 0.0, kDt, false);
  EXPECT_EQ(odometry.pose().theta_rad, before.theta_rad);
  EXPECT_EQ(odometry.pose().x_m, before.x_m);
}

}  // namespace
}  // namespace naoloop::walk
