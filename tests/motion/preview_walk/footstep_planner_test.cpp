// Footsteps from a walk command (footstep_planner.h): the ellipsoid and the change limit, the
// leading foot carrying sideways and turning steps without the feet crossing, the stop on both
// feet, bad commands refused; and a planned walk followed by the CoM (com_preview.h).
#include "motion/preview_walk/footstep_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "motion/preview_walk/com_preview.h"

namespace naoloop::preview_walk {
namespace {

const FootstepPlanner kPlanner{StepLimits{}, GaitTiming{}};

// How far `left` lies to the left of `right` across the heading `yaw_rad` (negative: crossed).
double lateral_gap_m(const Eigen::Vector2d& left, const Eigen::Vector2d& right, double yaw_rad) {
  return (left - right).dot(Eigen::Vector2d(-std::sin(yaw_rad), std::cos(yaw_rad)));
}

TEST(FootstepPlanner, AForwardWalkSpeedsUpWithinTheChangeLimitOnAlternatingFeet) {
  const FootstepPlan plan = kPlanner.plan({}, {0.2, 0.0, 0.0}, 6, 1.0);
  ASSERT_EQ(plan.supports.size(), 7u);
  const double expected_x[] = {0.0,  0.02, 0.06, 0.12,
                               0.20, 0.28, 0.36};  // steps of 0.02, 0.04, ... up to 0.08
  for (std::size_t i = 0; i < plan.supports.size(); ++i) {
    EXPECT_NEAR(plan.supports[i].foot_m.x(), expected_x[i], 1e-12) << i;
    EXPECT_NEAR(plan.supports[i].foot_m.y(), i % 2 == 0 ? -0.05 : 0.05, 1e-12) << "right foot first, " << i;
    EXPECT_NEAR(plan.supports[i].start_s, 1.0 + 0.4 * i, 1e-12);
  }
  EXPECT_NEAR(plan.end_s, 1.0 + 0.4 * 7, 1e-12);
  EXPECT_TRUE(plan.end_m.isApprox(Eigen::Vector2d(0.36, 0.0))) << "the stop: both feet at the last stance";
}

TEST(FootstepPlanner, AStepBeyondTheEllipsoidIsScaledOntoItKeepingItsDirection) {
  // 0.4 m forward and the leading foot's 0.8 m to the left, scaled by 1/sqrt(281) onto the
  // ellipsoid: 0.0239 m forward, within the change limit of the step before.
  const StancePose step = kPlanner.limited_step({1.0, 1.0, 0.0}, {0.02, 0.0, 0.0}, true);
  const StepLimits limits;
  const double size =
      std::pow(step.x_m / limits.max_forward_m, 2) + std::pow(step.y_m / limits.max_left_m, 2);
  EXPECT_NEAR(size, 1.0, 1e-12);
  EXPECT_NEAR(step.y_m / step.x_m, 2.0, 1e-12)
      << "the leading foot's share (2 x 0.4 m) against 0.4 m forward";
  const StancePose from_rest = kPlanner.limited_step({0.2, 0.0, 0.0}, {}, true);
  EXPECT_NEAR(from_rest.x_m, 0.02, 1e-12) << "inside the ellipsoid (0.08 m); the change limit acts";
}

TEST(FootstepPlanner, SidewaysAndTurningStepsAreTakenByTheLeadingFootAndTheFeetNeverCross) {
  for (const WalkCommand& command : {WalkCommand{0.0, 0.1, 0.0}, WalkCommand{0.0, -0.1, 0.0},
                                     WalkCommand{0.0, 0.0, 0.8}, WalkCommand{0.1, 0.05, -0.5}}) {
    const FootstepPlan plan = kPlanner.plan({}, command, 10, 0.0);
    // The stances' headings, step by step as the planner takes them.
    bool support_left = command.left_mps < 0.0 || (command.left_mps == 0.0 && command.turn_rad_s < 0.0);
    StancePose previous;
    double yaw_rad = 0.0;
    for (std::size_t i = 1; i < plan.supports.size(); ++i) {
      const bool left_swings = !support_left;
      previous = kPlanner.limited_step(command, previous, left_swings);
      yaw_rad += previous.yaw_rad;
      support_left = left_swings;
      // Consecutive supports are one left and one right foot: the left one lies to the left of the
      // right one across the heading of the stance they stand at.
      const Eigen::Vector2d& now = plan.supports[i].foot_m;
      const Eigen::Vector2d& before = plan.supports[i - 1].foot_m;
      const double gap =
          support_left ? lateral_gap_m(now, before, yaw_rad) : lateral_gap_m(before, now, yaw_rad);
      EXPECT_GT(gap, 0.05) << "step " << i << " of (" << command.forward_mps << ", " << command.left_mps
                           << ", " << command.turn_rad_s << ")";
    }
    if (command.turn_rad_s != 0.0) {
      EXPECT_NE(yaw_rad, 0.0);
    }
  }
  const FootstepPlan left_walk = kPlanner.plan({}, {0.0, 0.05, 0.0}, 10, 0.0);
  EXPECT_NEAR(left_walk.end_m.y(), 0.05 * 0.4 * 10, 1e-9) << "five steps of the left foot, 0.04 m each";
  const FootstepPlan too_fast = kPlanner.plan({}, {0.0, 0.1, 0.0}, 10, 0.0);
  EXPECT_NEAR(too_fast.end_m.y(), 5 * 0.05, 1e-9) << "0.08 m per leading step, cut to max_left_m";
  EXPECT_LT(left_walk.supports[0].foot_m.y(), 0.0) << "the right foot supports while the left one leads";
}

TEST(FootstepPlanner, ABadCommandOrLimitIsRefusedNamingIt) {
  const auto refusal = [](auto make) -> std::string {
    try {
      make();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(refusal([&] {
              kPlanner.plan({}, {nan, 0.0, 0.0}, 3, 0.0);
            }).find("forward_mps"),
            std::string::npos);
  EXPECT_NE(refusal([&] {
              kPlanner.plan({}, {0.1, 0.0, 0.0}, 0, 0.0);
            }).find("at least one step"),
            std::string::npos);
  StepLimits limits;
  limits.max_left_m = 0.0;
  EXPECT_NE(refusal([&] { FootstepPlanner(limits, GaitTiming{}); }).find("max_left_m"), std::string::npos);
  GaitTiming timing;
  timing.double_support_s = timing.step_s;
  EXPECT_NE(refusal([&] { FootstepPlanner(StepLimits{}, timing); }).find("shorter than step_s"),
            std::string::npos);
}

TEST(FootstepPlanner, ThePlannedWalkIsFollowedByTheCoMAtTheCommandedSpeed) {
  const FootstepPlan plan = kPlanner.plan({}, {0.15, 0.0, 0.0}, 12, 1.0);
  ComPreview walk(PreviewSettings{}, ZmpReference(plan), Eigen::Vector2d::Zero());
  double x_at_3_s = 0.0;
  double x_at_5_s = 0.0;
  while (walk.time_s() < plan.end_s + 2.0) {
    if (walk.time_s() < 3.0) x_at_3_s = walk.com_m().x();
    if (walk.time_s() < 5.0) x_at_5_s = walk.com_m().x();
    walk.step();
  }
  EXPECT_NEAR((x_at_5_s - x_at_3_s) / 2.0, 0.15, 0.0075) << "steady walking, 5 % of the command";
  EXPECT_NEAR(walk.com_m().x(), plan.end_m.x(), 0.005);
}

}  // namespace
}  // namespace naoloop::preview_walk
