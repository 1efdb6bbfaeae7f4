// The teammates' ball against the robot's own sight of it: the pose that saw it where the team says
// fits, its mirror image does not, and a sighting that is no sighting is refused.
#include "localization/amcl/team_ball.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace naoloop::amcl {
namespace {

BallSighting seen_from(const field::FieldPose& pose, const Eigen::Vector2d& ball_field_m) {
  BallSighting b;
  b.own_robot_m = pose.to_robot(ball_field_m);
  b.own_covariance_m2 = 0.05 * 0.05 * Eigen::Matrix2d::Identity();
  b.team_field_m = ball_field_m;
  b.team_covariance_m2 = 0.2 * 0.2 * Eigen::Matrix2d::Identity();
  return b;
}

TEST(TeamBall, ThePoseThatSawTheBallWhereTheTeamSaysFitsAndItsMirrorDoesNot) {
  const field::FieldPose truth{-1.5, 0.8, 0.3};
  const BallSighting b = seen_from(truth, {-0.5, 1.2});
  EXPECT_NEAR(ball_squared_mahalanobis(truth, b), 0.0, 1e-12);
  // The ball 2 |b| = 2.6 m away from the team's: far beyond a 3 sigma gate.
  EXPECT_GT(ball_squared_mahalanobis(truth.mirrored(), b), 100.0);
  // 0.2 m off along x with sigma^2 = 0.04 + 0.0025: m^2 = 0.04 / 0.0425.
  const field::FieldPose shifted{truth.x_m + 0.2, truth.y_m, truth.theta_rad};
  EXPECT_NEAR(ball_squared_mahalanobis(shifted, b), 0.04 / 0.0425, 1e-9);
}

TEST(TeamBall, ASightingThatIsNoSightingIsRefused) {
  BallSighting b = seen_from({0.0, 0.0, 0.0}, {1.0, 0.0});
  EXPECT_NO_THROW(check_ball_sighting(b));
  b.own_robot_m.x() = std::nan("");
  EXPECT_THROW(check_ball_sighting(b), std::invalid_argument);
  b = seen_from({0.0, 0.0, 0.0}, {1.0, 0.0});
  b.team_covariance_m2(1, 1) = -0.01;
  EXPECT_THROW(check_ball_sighting(b), std::invalid_argument);
  b = seen_from({0.0, 0.0, 0.0}, {1.0, 0.0});
  b.own_covariance_m2(0, 1) = 1.0;  // not symmetric
  EXPECT_THROW(check_ball_sighting(b), std::invalid_argument);
}

}  // namespace
}  // namespace naoloop::amcl
