// Step adjustment from the capture point (capture_step.h): the pendulum's capture point, no shift
// without a push, a push's shift towards it, the clamp, bad figures refused.
#include "motion/preview_walk/capture_step.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "motion/preview_walk/cart_table.h"

namespace naoloop::preview_walk {
namespace {

constexpr double kHeightM = 0.26;

TEST(CaptureStep, TheCapturePointOfACoMAtRestAboveTheZmpStaysThere) {
  CoMState2d still;
  still.position_m = Eigen::Vector2d(0.1, -0.02);
  EXPECT_TRUE(predicted_capture_point_m(still, still.position_m, 0.3, kHeightM).isApprox(still.position_m));
}

TEST(CaptureStep, ThePendulumDivergesFromTheZmpAsItsEquationSays) {
  CoMState2d com;
  com.velocity_mps = Eigen::Vector2d(0.2, 0.0);
  const double w = std::sqrt(kGravity_m_s2 / kHeightM);
  const Eigen::Vector2d xi = predicted_capture_point_m(com, Eigen::Vector2d::Zero(), 0.25, kHeightM);
  EXPECT_NEAR(xi.x(), 0.2 / w * std::exp(w * 0.25), 1e-12);
  EXPECT_NEAR(xi.y(), 0.0, 1e-12);
}

TEST(CaptureStep, APushMovesTheNextFootTowardsItUpToTheLimit) {
  const Eigen::Vector2d planned_foot(0.06, 0.05);
  CoMState2d planned;
  planned.position_m = Eigen::Vector2d(0.0, -0.02);
  planned.velocity_mps = Eigen::Vector2d(0.15, 0.1);
  const Eigen::Vector2d zmp(0.0, -0.05);
  EXPECT_TRUE(
      adjusted_foot_m(planned_foot, planned, planned, zmp, 0.2, kHeightM, 0.05).isApprox(planned_foot))
      << "no push, no shift";
  CoMState2d pushed = planned;
  pushed.velocity_mps.x() += 0.05;  // a small push from behind
  const Eigen::Vector2d small = adjusted_foot_m(planned_foot, planned, pushed, zmp, 0.2, kHeightM, 0.05);
  const double w = std::sqrt(kGravity_m_s2 / kHeightM);
  EXPECT_NEAR(small.x() - planned_foot.x(), 0.05 / w * std::exp(w * 0.2), 1e-12);
  EXPECT_NEAR(small.y(), planned_foot.y(), 1e-12);
  pushed.velocity_mps.x() += 0.5;  // a hard one: the shift is cut to the limit
  const Eigen::Vector2d large = adjusted_foot_m(planned_foot, planned, pushed, zmp, 0.2, kHeightM, 0.05);
  EXPECT_NEAR((large - planned_foot).norm(), 0.05, 1e-12);
  EXPECT_GT(large.x(), planned_foot.x());
}

TEST(CaptureStep, BadFiguresAreRefused) {
  const CoMState2d c;
  const Eigen::Vector2d p = Eigen::Vector2d::Zero();
  EXPECT_THROW(adjusted_foot_m(p, c, c, p, -0.1, kHeightM, 0.05), std::invalid_argument);
  EXPECT_THROW(adjusted_foot_m(p, c, c, p, 0.1, 0.0, 0.05), std::invalid_argument);
  EXPECT_THROW(adjusted_foot_m(p, c, c, p, 0.1, kHeightM, std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
  CoMState2d bad;
  bad.velocity_mps.x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(adjusted_foot_m(p, c, bad, p, 0.1, kHeightM, 0.05), std::invalid_argument);
}

}  // namespace
}  // namespace naoloop::preview_walk
