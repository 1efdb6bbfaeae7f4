#include "behaviour/core/ball_play.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "behaviour/core/walk_to_pose.h"

namespace naoloop::behaviour {
namespace {

constexpr double kGoalX_m = 4.5;

PoseEstimate at(double x_m, double y_m, double theta_rad) { return {{x_m, y_m, theta_rad}, 0.05, 0.05}; }
TeamBall ball_at(double x_m, double y_m) { return {true, x_m, y_m, 0.0}; }

TEST(PlayBall, KicksWithTheLeftFootWhenTheBallIsInFrontOfIt) {
  const BehaviourOutput out = play_ball(at(-0.18, -0.05, 0.0), ball_at(0, 0), kGoalX_m, 0.0, {});
  EXPECT_EQ(out.action, Action::kKick);
  EXPECT_EQ(out.command.motion, Motion::kKick);
  EXPECT_EQ(out.command.kick_foot, KickFoot::kLeft);
  const BehaviourOutput right = play_ball(at(-0.18, 0.05, 0.0), ball_at(0, 0), kGoalX_m, 0.0, {});
  EXPECT_EQ(right.command.kick_foot, KickFoot::kRight);
}

TEST(PlayBall, WithoutAKickWalksThroughTheBallCentringIt) {
  BehaviourParameters p;
  p.ball.kick = false;
  const BehaviourOutput out = play_ball(at(-0.18, -0.05, 0.0), ball_at(0, 0), kGoalX_m, 0.0, p);
  EXPECT_EQ(out.action, Action::kDribble);
  EXPECT_EQ(out.command.motion, Motion::kWalk);
  EXPECT_DOUBLE_EQ(out.command.forward_mps, p.ball.dribble_mps);
  EXPECT_NEAR(out.command.left_mps, p.ball.dribble_lateral_gain_per_s * 0.05,
              1e-12);  // the ball is to its left
}

TEST(PlayBall, GoesAroundTheBallFromTheWrongSide) {
  // Between the ball and the opponent goal, facing the ball: around it on its own (+y) side.
  const BehaviourOutput out = play_ball(at(1.0, 0.1, M_PI), ball_at(0, 0), kGoalX_m, 0.0, {});
  EXPECT_EQ(out.action, Action::kGoAroundBall);
  EXPECT_GT(out.command.forward_mps, 0.0);
  EXPECT_LT(out.command.turn_rad_s, 0.0);  // facing -x, the +y side is to its right
}

TEST(PlayBall, FromBehindGoesToThePointBehindTheBall) {
  const BehaviourOutput out = play_ball(at(-2.0, -1.0, 0.0), ball_at(0, 0), kGoalX_m, 0.0, {});
  EXPECT_EQ(out.action, Action::kGoBehindBall);
  EXPECT_GT(out.command.forward_mps, 0.0);
  EXPECT_GT(out.command.turn_rad_s, 0.0);  // the point (-0.25, 0) is to its left
}

TEST(PlayBall, ThePointBehindTheBallFacesTheAim) {
  const team::Pose2 b = behind_ball_pose(ball_at(1.0, 1.0), kGoalX_m, 0.0, 0.25);
  EXPECT_NEAR(std::hypot(b.x_m - 1.0, b.y_m - 1.0), 0.25, 1e-12);
  EXPECT_NEAR(b.theta_rad, std::atan2(-1.0, 3.5), 1e-12);
  EXPECT_LT(b.x_m, 1.0);  // on the far side from the aim
}

// Integrates the commands of a robot that starts beyond the ball (at dt 0.1 s, the speeds as the
// robot frame's): the path goes round the ball without touching it and ends behind it, facing the
// goal, with a kick.
TEST(PlayBall, APathFromBeyondTheBallEndsBehindItFacingTheGoal) {
  const TeamBall ball = ball_at(1.0, 0.5);
  PoseEstimate own = at(2.5, 0.6, M_PI);
  double closest_m = 1e9;
  BehaviourOutput out;
  int steps = 0;
  for (; steps < 600; ++steps) {
    out = play_ball(own, ball, kGoalX_m, 0.0, {});
    if (out.command.motion == Motion::kKick) break;
    const WalkCommand& c = out.command;
    const double th = own.pose.theta_rad;
    own.pose.x_m += 0.1 * (std::cos(th) * c.forward_mps - std::sin(th) * c.left_mps);
    own.pose.y_m += 0.1 * (std::sin(th) * c.forward_mps + std::cos(th) * c.left_mps);
    own.pose.theta_rad = wrap_angle_rad(th + 0.1 * c.turn_rad_s);
    closest_m = std::min(closest_m, std::hypot(own.pose.x_m - ball.x_m, own.pose.y_m - ball.y_m));
  }
  ASSERT_EQ(out.action, Action::kKick)
      << "after " << steps << " steps at " << own.pose.x_m << ", " << own.pose.y_m;
  EXPECT_GT(closest_m, 0.15);  // the torso never came within 15 cm of the ball
  const double aim_rad = std::atan2(0.0 - ball.y_m, kGoalX_m - ball.x_m);
  EXPECT_LT(std::abs(wrap_angle_rad(own.pose.theta_rad - aim_rad)), BallParameters{}.through_heading_rad);
  const RobotPoint b = to_robot_frame(own.pose, ball.x_m, ball.y_m);
  EXPECT_GT(b.x_m, 0.0);  // the ball is in front
}

}  // namespace
}  // namespace naoloop::behaviour
