#include "behaviour/core/walk_to_pose.h"

#include <gtest/gtest.h>

#include <cmath>

namespace naoloop::behaviour {
namespace {

constexpr double kPi = 3.14159265358979323846;

PoseEstimate at(double x_m, double y_m, double theta_rad, double std_m = 0.05) {
  return {{x_m, y_m, theta_rad}, std_m, 0.05};
}

TEST(WalkToPose, TurnsOnTheSpotTowardsATargetBehindItFirst) {
  const GoToResult r = walk_to_pose(at(0, 0, 0), {-2.0, 0.5, 0.0}, false, {}, {});
  EXPECT_EQ(r.output.action, Action::kGoToPost);
  EXPECT_EQ(r.output.command.forward_mps, 0.0);
  EXPECT_GT(r.output.command.turn_rad_s, 0.0);  // the target is behind and to the left: turn left
  EXPECT_DOUBLE_EQ(r.output.command.turn_rad_s, WalkLimits{}.max_turn_rad_s);
}

TEST(WalkToPose, WalksForwardAtTheLimitTowardsATargetAhead) {
  const GoToResult r = walk_to_pose(at(-3, 0, 0), {1.0, 0.0, 1.0}, false, {}, {});
  EXPECT_EQ(r.output.action, Action::kGoToPost);
  EXPECT_DOUBLE_EQ(r.output.command.forward_mps, WalkLimits{}.max_forward_mps);
  EXPECT_DOUBLE_EQ(r.output.command.left_mps, 0.0);
  EXPECT_DOUBLE_EQ(r.output.command.turn_rad_s, 0.0);  // far: the final heading does not matter yet
}

TEST(WalkToPose, AlignsToTheTargetsHeadingWhenClose) {
  // 0.1 m ahead and 0.05 m to the right of a robot facing +y (within the walk's limits at 1/s)
  const GoToResult r = walk_to_pose(at(1.0, 1.0, kPi / 2), {1.05, 1.1, 0.0}, false, {}, {});
  EXPECT_EQ(r.output.action, Action::kAlign);
  EXPECT_NEAR(r.output.command.forward_mps, 0.1, 1e-9);                         // robot frame: 0.1 m ahead
  EXPECT_NEAR(r.output.command.left_mps, -0.05, 1e-9);                          // 0.05 m to its right
  EXPECT_DOUBLE_EQ(r.output.command.turn_rad_s, -WalkLimits{}.max_turn_rad_s);  // turn right to theta 0
}

TEST(WalkToPose, StandsWithinToleranceAndKeepsStandingUntilItLeavesTheWiderOne) {
  const team::Pose2 target{2.0, -1.0, 0.5};
  GoToResult r = walk_to_pose(at(2.1, -1.0, 0.45), target, false, {}, {});
  EXPECT_EQ(r.output.action, Action::kAtPost);
  EXPECT_EQ(r.output.command.motion, Motion::kStand);
  // 0.25 m off: not arrived when coming from afar, still there once arrived (leave_m 0.3).
  EXPECT_FALSE(walk_to_pose(at(2.25, -1.0, 0.5), target, false, {}, {}).at_target);
  EXPECT_TRUE(walk_to_pose(at(2.25, -1.0, 0.5), target, true, {}, {}).at_target);
  EXPECT_FALSE(walk_to_pose(at(2.35, -1.0, 0.5), target, true, {}, {}).at_target);
}

TEST(WalkToPose, AnUncertainPoseWidensTheTolerance) {
  const team::Pose2 target{0.0, 0.0, 0.0};
  EXPECT_FALSE(walk_to_pose(at(0.25, 0.0, 0.0, 0.05), target, false, {}, {}).at_target);
  EXPECT_TRUE(walk_to_pose(at(0.25, 0.0, 0.0, 0.3), target, false, {}, {}).at_target);
}

TEST(WalkToPose, StaysWithinTheEnginesLimits) {
  WalkLimits limits;
  limits.max_left_mps = 0.05;
  const GoToResult r = walk_to_pose(at(0, 0, 0), {-0.5, 0.5, 3.0}, false, {}, limits);
  EXPECT_GE(r.output.command.forward_mps, -limits.max_backward_mps);
  EXPECT_LE(std::abs(r.output.command.left_mps), 0.05);
  EXPECT_LE(std::abs(r.output.command.turn_rad_s), limits.max_turn_rad_s);
}

TEST(WalkToPose, WrapsAnglesIntoHalfOpenPi) {
  EXPECT_NEAR(wrap_angle_rad(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle_rad(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle_rad(0.3), 0.3, 1e-12);
}

}  // namespace
}  // namespace naoloop::behaviour
