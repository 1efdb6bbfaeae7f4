// The estimate is the main cluster's, not the mean of a cloud that holds the field's mirror image.
#include "localization/amcl/pose_estimate.h"

#include <gtest/gtest.h>

namespace naoloop::amcl {
namespace {

TEST(PoseEstimate, TheMainClusterWinsOverItsMirrorImage) {
  std::vector<Particle> particles;
  for (int i = 0; i < 70; ++i) particles.push_back({{-2.0 + 0.001 * (i % 7), 1.0, 0.5}, 0.01});
  for (int i = 0; i < 30; ++i) particles.push_back({{2.0, -1.0, 0.5 - field::kPi}, 0.01});
  const PoseEstimate e = main_cluster_estimate(particles, 0.5, 0.5);
  EXPECT_NEAR(e.pose.x_m, -1.997, 1e-3);
  EXPECT_NEAR(e.pose.y_m, 1.0, 1e-12);
  EXPECT_NEAR(e.pose.theta_rad, 0.5, 1e-12);
  EXPECT_NEAR(e.cluster_weight, 0.7, 1e-12);
}

TEST(PoseEstimate, TheCovarianceIsTheClustersSpread) {
  std::vector<Particle> particles;
  const double d = 0.1;
  for (const double dx : {-d, d}) {
    for (const double dt : {-0.05, 0.05}) particles.push_back({{dx, 0.0, field::kPi + dt}, 0.25});
  }
  const PoseEstimate e = main_cluster_estimate(particles, 0.5, 0.5);
  EXPECT_NEAR(e.covariance(0, 0), d * d, 1e-12);
  EXPECT_NEAR(e.covariance(1, 1), 0.0, 1e-12);
  EXPECT_NEAR(e.covariance(2, 2), 0.05 * 0.05, 1e-12);  // across the +-pi seam
  EXPECT_NEAR(std::abs(e.pose.theta_rad), field::kPi, 1e-12);
}

// A track of 40 % of the weight and an injected cluster of 60 %: the estimate keeps to the track;
// once the other holds more than twice the track's weight, it moves there.
std::vector<Particle> track_and_other(double track_share) {
  std::vector<Particle> particles;
  for (int i = 0; i < 10; ++i) particles.push_back({{-3.0, 2.0, -1.5}, track_share / 10});
  for (int i = 0; i < 10; ++i) particles.push_back({{1.0, -1.0, 3.0}, (1.0 - track_share) / 10});
  return particles;
}

TEST(PoseEstimate, TheTrackedClusterHoldsUntilAnotherWeighsTwiceAsMuch) {
  const field::FieldPose previous{-2.9, 2.1, -1.45};
  const PoseEstimate kept = tracked_cluster_estimate(track_and_other(0.4), 0.5, 0.5, previous, 2.0);
  EXPECT_NEAR(kept.pose.x_m, -3.0, 1e-12);
  EXPECT_NEAR(kept.cluster_weight, 0.4, 1e-12);
  EXPECT_NEAR(main_cluster_estimate(track_and_other(0.4), 0.5, 0.5).pose.x_m, 1.0, 1e-12);
  const PoseEstimate moved = tracked_cluster_estimate(track_and_other(0.3), 0.5, 0.5, previous, 2.0);
  EXPECT_NEAR(moved.pose.x_m, 1.0, 1e-12);
  // No particle near the previous estimate: the main cluster.
  const PoseEstimate lost = tracked_cluster_estimate(track_and_other(0.4), 0.5, 0.5, {4.0, 0.0, 0.0}, 2.0);
  EXPECT_NEAR(lost.pose.x_m, 1.0, 1e-12);
}

}  // namespace
}  // namespace naoloop::amcl
