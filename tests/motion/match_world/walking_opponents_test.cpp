// The walkers' behaviour on its own (no physics): towards the ball at their speed, turning no faster
// than their limit, stopping short of the ball, keeping apart and out of their own goal area.
#include "motion/match_world/walking_opponents.h"

#include <gtest/gtest.h>

#include <cmath>

namespace naoloop::match_world {
namespace {

constexpr double kDtS = 0.002;

int steps_for(double seconds) { return static_cast<int>(std::lround(seconds / kDtS)); }

double distance_m(const FieldPose& p, const Eigen::Vector2d& at) {
  return std::hypot(p.x_m - at.x(), p.y_m - at.y());
}

TEST(WalkingOpponents, AWalkerFacingTheBallWalksAtItsSpeedAndStopsShortOfIt) {
  const WalkerParameters parameters;  // 0.15 m/s, 0.5 rad/s, 0.25 m short
  WalkingOpponents walkers({{1.0, 0.0, M_PI}}, parameters);
  const Eigen::Vector2d ball(-1.0, 0.0);
  for (int k = 0; k < steps_for(4.0); ++k) walkers.step(ball, kDtS);
  EXPECT_NEAR(walkers.poses()[0].x_m, 1.0 - 4.0 * 0.15, 1e-6);  // straight on at 0.15 m/s
  EXPECT_NEAR(walkers.poses()[0].y_m, 0.0, 1e-9);
  for (int k = 0; k < steps_for(20.0); ++k) walkers.step(ball, kDtS);
  EXPECT_NEAR(distance_m(walkers.poses()[0], ball), parameters.stop_short_m, 1e-6);
  const FieldPose stopped = walkers.poses()[0];
  for (int k = 0; k < steps_for(1.0); ++k) walkers.step(ball, kDtS);
  EXPECT_EQ(walkers.poses()[0].x_m, stopped.x_m);  // it stays there
}

TEST(WalkingOpponents, AWalkerTurnsNoFasterThanItsLimitAndWaitsWhileTheBallIsBehindIt) {
  WalkerParameters parameters;
  parameters.turn_rad_s = 0.5;
  WalkingOpponents walkers({{0.0, 0.0, 0.0}}, parameters);
  const Eigen::Vector2d ball(-2.0, 0.0);  // straight behind it
  for (int k = 0; k < steps_for(1.0); ++k) walkers.step(ball, kDtS);
  EXPECT_NEAR(std::abs(walkers.poses()[0].heading_rad), 0.5, 1e-6);
  EXPECT_NEAR(walkers.poses()[0].x_m, 0.0, 1e-12);  // the ball more than 90 deg off: no step yet
  for (int k = 0; k < steps_for(8.0); ++k) walkers.step(ball, kDtS);
  const FieldPose& p = walkers.poses()[0];
  const double bearing_rad = std::atan2(ball.y() - p.y_m, ball.x() - p.x_m);
  EXPECT_NEAR(std::remainder(bearing_rad - p.heading_rad, 2.0 * M_PI), 0.0, 1e-3);  // turned round
  EXPECT_LT(p.x_m, -0.5);                                                           // and walked
}

TEST(WalkingOpponents, WalkersKeepApartAroundTheBall) {
  const WalkerParameters parameters;
  WalkingOpponents walkers({{1.0, 0.3, M_PI}, {1.0, -0.3, M_PI}, {-1.0, 0.0, 0.0}}, parameters);
  const Eigen::Vector2d ball(0.0, 0.0);
  double closest_m = 10.0;
  for (int k = 0; k < steps_for(15.0); ++k) {
    walkers.step(ball, kDtS);
    const auto& p = walkers.poses();
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        closest_m = std::min(closest_m, std::hypot(p[i].x_m - p[j].x_m, p[i].y_m - p[j].y_m));
  }
  EXPECT_GE(closest_m, kMinWalkerSpacingM);
  // The one from -x reaches its stop; the two coming side by side hold each other 0.4 m apart a
  // little farther out (0.67 m): all three crowd the ball.
  const std::vector<FieldPose>& p = walkers.poses();
  EXPECT_NEAR(distance_m(p[2], ball), parameters.stop_short_m, 1e-6);
  EXPECT_NEAR(std::hypot(p[0].x_m - p[1].x_m, p[0].y_m - p[1].y_m), kMinWalkerSpacingM, 0.01);
  for (const FieldPose& w : p) EXPECT_LT(distance_m(w, ball), 0.7);
}

TEST(WalkingOpponents, AWalkerDoesNotEnterItsOwnGoalAreaButOneThatStartsThereLeavesIt) {
  const WalkerParameters parameters;
  const Eigen::Vector2d ball_in_goal_area(4.3, 0.0);
  WalkingOpponents outside({{3.0, 0.0, 0.0}}, parameters);
  for (int k = 0; k < steps_for(15.0); ++k) outside.step(ball_in_goal_area, kDtS);
  EXPECT_FALSE(in_own_goal_area(outside.poses()[0].x_m, outside.poses()[0].y_m));
  EXPECT_GT(outside.poses()[0].x_m, 3.85);  // waiting at the area's edge (x = 3.9)
  WalkingOpponents keeper({{4.2, 0.0, M_PI}}, parameters);
  for (int k = 0; k < steps_for(15.0); ++k) keeper.step(Eigen::Vector2d(2.0, 0.0), kDtS);
  EXPECT_FALSE(in_own_goal_area(keeper.poses()[0].x_m, keeper.poses()[0].y_m));
  EXPECT_NEAR(keeper.poses()[0].x_m, 2.25, 1e-6);
  keeper.reset();
  EXPECT_EQ(keeper.poses()[0].x_m, 4.2);
}

}  // namespace
}  // namespace naoloop::match_world
