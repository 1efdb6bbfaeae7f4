// The ball filter on scripted sightings: a still ball, a rolling one, a gated outlier and a restart,
// the pose's uncertainty in the sighting, losing the ball, several balls in a frame, bad input.
#include "localization/ball_filter/ball_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace naoloop::ball_filter {
namespace {

PoseWithCovariance pose_at(double x, double y, double theta, double position_std_m = 0.0,
                           double heading_std_rad = 0.0) {
  PoseWithCovariance p;
  p.pose = {x, y, theta};
  p.covariance =
      Eigen::Vector3d(position_std_m * position_std_m + 1e-12, position_std_m * position_std_m + 1e-12,
                      heading_std_rad * heading_std_rad + 1e-12)
          .asDiagonal();
  return p;
}

// The percept of a ball at `field_m` seen from `pose`, with `std_m` of noise drawn from `random`.
BallSighting sighting(const Eigen::Vector2d& field_m, const field::FieldPose& pose, double std_m,
                      std::mt19937& random) {
  std::normal_distribution<double> noise(0.0, std_m);
  const double c = std::cos(pose.theta_rad), s = std::sin(pose.theta_rad);
  const Eigen::Vector2d d = field_m - pose.position_m();
  BallSighting b;
  b.robot_m = Eigen::Vector2d(c * d.x() + s * d.y(), -s * d.x() + c * d.y()) +
              Eigen::Vector2d(noise(random), noise(random));
  b.covariance_m2 = std_m * std_m * Eigen::Matrix2d::Identity();
  return b;
}

TEST(BallFilter, ASeenBallIsPlacedThroughThePoseInTheFieldFrame) {
  BallFilter filter;
  EXPECT_FALSE(filter.estimate(0.0).known);
  BallSighting ahead;
  ahead.robot_m = {1.0, 0.0};
  ahead.covariance_m2 = 0.01 * Eigen::Matrix2d::Identity();
  EXPECT_EQ(filter.add_frame(1.0, {ahead}, pose_at(2.0, -1.0, M_PI / 2)), FrameOutcome::kStarted);
  const BallEstimate e = filter.estimate(1.0);
  EXPECT_TRUE(e.known);
  EXPECT_NEAR(e.position_m.x(), 2.0, 1e-12);
  EXPECT_NEAR(e.position_m.y(), 0.0, 1e-12);
  EXPECT_EQ(e.sightings, 1);
  EXPECT_DOUBLE_EQ(e.age_s, 0.0);
}

TEST(BallFilter, AStillBallConvergesAndItsCovarianceShrinks) {
  BallFilter filter;
  std::mt19937 random(3);
  const Eigen::Vector2d ball(1.5, 0.8);
  const auto pose = pose_at(0.0, 0.0, 0.3);
  double first_variance = 0.0;
  for (int k = 0; k < 60; ++k) {
    filter.add_frame(0.1 * k, {sighting(ball, pose.pose, 0.05, random)}, pose);
    if (k == 0) first_variance = filter.estimate(0.0).position_covariance_m2.trace();
  }
  const BallEstimate e = filter.estimate(5.9);
  EXPECT_LT((e.position_m - ball).norm(), 0.03);
  EXPECT_LT(e.position_covariance_m2.trace(), 0.5 * first_variance);
  // What velocity the noise leaves, friction takes off: a second later the ball is still there.
  EXPECT_LT((filter.estimate(6.9).position_m - ball).norm(), 0.05);
  EXPECT_NEAR(filter.estimate(6.9).velocity_mps.norm(), 0.0, 1e-9);
  EXPECT_EQ(e.sightings, 60);
}

// A ball rolled at 1 m/s along +x on the match world's carpet stops after v^2 / 2a = 0.70 m: the
// filter learns its velocity and predicts where it stops.
TEST(BallFilter, ARollingBallsVelocityIsLearnedAndItsStopPredicted) {
  BallFilter filter;
  std::mt19937 random(4);
  const auto pose = pose_at(-1.0, 0.5, 0.0);
  const double a = filter.parameters().rolling_deceleration_mps2;
  const auto true_x = [&](double t) {
    const double moving = std::min(t, 1.0 / a);
    return moving - 0.5 * a * moving * moving;
  };
  for (int k = 0; k <= 8; ++k) {  // 0.4 s of sightings at 20 Hz
    const double t = 0.05 * k;
    filter.add_frame(t, {sighting({true_x(t), 0.0}, pose.pose, 0.01, random)}, pose);
  }
  const BallEstimate now = filter.estimate(0.4);
  EXPECT_NEAR(now.velocity_mps.x(), 1.0 - a * 0.4, 0.15);
  EXPECT_NEAR(now.velocity_mps.y(), 0.0, 0.1);
  const BallEstimate stopped = filter.estimate(5.0);
  EXPECT_NEAR(stopped.position_m.x(), 1.0 / (2 * a), 0.12);
  EXPECT_NEAR(stopped.velocity_mps.norm(), 0.0, 1e-9);
}

TEST(BallFilter, AnOutlierIsGatedAndThreeInARowRestartTheTrack) {
  BallFilter filter;
  std::mt19937 random(5);
  const auto pose = pose_at(0.0, 0.0, 0.0);
  for (int k = 0; k < 10; ++k)
    filter.add_frame(0.1 * k, {sighting({1.0, 0.0}, pose.pose, 0.03, random)}, pose);
  const Eigen::Vector2d before = filter.estimate(0.9).position_m;
  const Eigen::Vector2d kicked(3.0, 1.0);
  EXPECT_EQ(filter.add_frame(1.0, {sighting(kicked, pose.pose, 0.03, random)}, pose), FrameOutcome::kGated);
  EXPECT_LT((filter.estimate(1.0).position_m - before).norm(), 0.05);
  EXPECT_EQ(filter.add_frame(1.1, {sighting(kicked, pose.pose, 0.03, random)}, pose), FrameOutcome::kGated);
  EXPECT_EQ(filter.add_frame(1.2, {sighting(kicked, pose.pose, 0.03, random)}, pose),
            FrameOutcome::kRestarted);
  EXPECT_LT((filter.estimate(1.2).position_m - kicked).norm(), 0.1);
  EXPECT_EQ(filter.estimate(1.2).sightings, 1);
}

// The heading's uncertainty moves a far ball sideways: the sighting (and so a new track) is wider
// across the line of sight by about distance x heading deviation.
TEST(BallFilter, ThePosesUncertaintyWidensTheSighting) {
  BallSighting far;
  far.robot_m = {3.0, 0.0};
  far.covariance_m2 = 0.0025 * Eigen::Matrix2d::Identity();
  BallFilter sure, unsure;
  sure.add_frame(0.0, {far}, pose_at(0.0, 0.0, 0.0));
  unsure.add_frame(0.0, {far}, pose_at(0.0, 0.0, 0.0, 0.0, 0.1));
  const Eigen::Matrix2d a = sure.estimate(0.0).position_covariance_m2;
  const Eigen::Matrix2d b = unsure.estimate(0.0).position_covariance_m2;
  EXPECT_NEAR(a(1, 1), 0.0025, 1e-9);
  EXPECT_NEAR(b(1, 1), 0.0025 + 0.09, 1e-6);  // (3 m x 0.1 rad)^2 across
  EXPECT_NEAR(b(0, 0), 0.0025, 1e-6);         // not along
}

TEST(BallFilter, ABallNotSeenForLongIsUnknownAndTheNextSightingStartsAgain) {
  BallFilter filter;
  std::mt19937 random(6);
  const auto pose = pose_at(0.0, 0.0, 0.0);
  filter.add_frame(0.0, {sighting({1.0, 1.0}, pose.pose, 0.03, random)}, pose);
  filter.add_frame(0.5, {}, pose);
  EXPECT_TRUE(filter.estimate(3.0).known);
  EXPECT_FALSE(filter.estimate(4.5).known);
  EXPECT_NEAR(filter.estimate(4.5).age_s, 4.5, 1e-12);
  EXPECT_EQ(filter.add_frame(5.0, {sighting({-2.0, 0.0}, pose.pose, 0.03, random)}, pose),
            FrameOutcome::kStarted);
  EXPECT_TRUE(filter.estimate(5.0).known);
  EXPECT_LT((filter.estimate(5.0).position_m - Eigen::Vector2d(-2.0, 0.0)).norm(), 0.15);
}

TEST(BallFilter, OfSeveralBallsInAFrameTheOneNearThePredictionIsFused) {
  BallFilter filter;
  std::mt19937 random(7);
  const auto pose = pose_at(0.0, 0.0, 0.0);
  for (int k = 0; k < 5; ++k)
    filter.add_frame(0.1 * k, {sighting({1.0, 0.0}, pose.pose, 0.03, random)}, pose);
  const std::vector<BallSighting> two = {sighting({2.5, -1.0}, pose.pose, 0.03, random),
                                         sighting({1.02, 0.01}, pose.pose, 0.03, random)};
  EXPECT_EQ(filter.add_frame(0.5, two, pose), FrameOutcome::kFused);
  EXPECT_LT((filter.estimate(0.5).position_m - Eigen::Vector2d(1.0, 0.0)).norm(), 0.05);
}

TEST(BallFilter, RefusesBadInputNamingItAndKeepsItsTrack) {
  BallFilter filter;
  const auto pose = pose_at(0.0, 0.0, 0.0);
  BallSighting b;
  b.robot_m = {1.0, 0.0};
  b.covariance_m2 = 0.01 * Eigen::Matrix2d::Identity();
  filter.add_frame(0.0, {b}, pose);
  BallSighting nan = b;
  nan.robot_m.x() = std::nan("");
  try {
    filter.add_frame(0.1, {nan}, pose);
    FAIL() << "a NaN ball was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ball 0: position not finite"), std::string::npos) << e.what();
  }
  BallSighting flat = b;
  flat.covariance_m2 << 1.0, 2.0, 2.0, 1.0;
  EXPECT_THROW(filter.add_frame(0.1, {flat}, pose), std::invalid_argument);
  auto bad_pose = pose;
  bad_pose.pose.theta_rad = INFINITY;
  EXPECT_THROW(filter.add_frame(0.1, {b}, bad_pose), std::invalid_argument);
  EXPECT_EQ(filter.estimate(0.1).sightings, 1);
  EXPECT_NEAR(filter.estimate(0.1).position_m.x(), 1.0, 1e-12);
  BallFilterParameters p;
  p.gate = -1.0;
  EXPECT_THROW(BallFilter{p}, std::invalid_argument);
}

}  // namespace
}  // namespace naoloop::ball_filter
