#include "behaviour/core/keeper.h"

#include <gtest/gtest.h>

#include <cmath>

namespace naoloop::behaviour {
namespace {

TeamBall ball_at(double x_m, double y_m) { return {true, x_m, y_m, 0.0}; }

TEST(KeeperPlace, StandsOnTheLineBetweenTheBallAndTheGoalCentre) {
  const team::FieldGeometry field;
  const KeeperParameters k;
  const team::Pose2 p = keeper_place(ball_at(-2.5, 1.0), field, k);
  // On the line from (-4.5, 0) to (-2.5, 1): the cross product of (p - G) and (ball - G) is zero.
  EXPECT_NEAR((p.x_m + 4.5) * 1.0 - p.y_m * 2.0, 0.0, 1e-9);
  EXPECT_NEAR(std::hypot(p.x_m + 4.5, p.y_m), k.distance_from_goal_m, 1e-9);
  EXPECT_NEAR(p.theta_rad, std::atan2(1.0 - p.y_m, -2.5 - p.x_m), 1e-9);  // facing the ball
}

TEST(KeeperPlace, StaysInFrontOfItsGoalForABallNearTheCorner) {
  const team::Pose2 p = keeper_place(ball_at(-3.5, 2.9), {}, {});
  EXPECT_NEAR(p.y_m, KeeperParameters{}.max_abs_y_m, 1e-9);  // pulled in along the line
  EXPECT_GE(p.x_m, -4.5 + 0.1);
  EXPECT_NEAR((p.x_m + 4.5) * 2.9 - p.y_m * 1.0, 0.0, 1e-9);  // still on the line
  // A ball level with the goal line: in front of the goal, 0.1 m off the line at least.
  const team::Pose2 q = keeper_place(ball_at(-4.45, -2.0), {}, {});
  EXPECT_GE(q.x_m, -4.5 + 0.1 - 1e-12);
  EXPECT_GE(q.y_m, -KeeperParameters{}.max_abs_y_m - 1e-9);
}

TEST(KeeperPlace, WithoutABallGuardsTheMiddleFacingTheField) {
  const team::Pose2 p = keeper_place(TeamBall{}, {}, {});
  EXPECT_NEAR(p.x_m, -4.5 + KeeperParameters{}.distance_from_goal_m, 1e-12);
  EXPECT_EQ(p.y_m, 0.0);
  EXPECT_EQ(p.theta_rad, 0.0);
}

}  // namespace
}  // namespace naoloop::behaviour
