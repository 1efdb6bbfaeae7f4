// The swing foot (swing_trajectory.h): on the floor at both ends with zero velocity, at its height
// half way, monotonic along the step; bad swings refused.
#include "motion/preview_walk/swing_trajectory.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

namespace naoloop::preview_walk {
namespace {

Swing a_step() {
  Swing s;
  s.from.position_m = Eigen::Vector3d(0.0, 0.05, 0.0);
  s.to.position_m = Eigen::Vector3d(0.12, 0.07, 0.0);
  s.to.yaw_rad = 0.3;
  s.lift_off_s = 1.0;
  s.touchdown_s = 1.32;
  s.height_m = 0.025;
  return s;
}

TEST(SwingTrajectory, TheFootLeavesAndLandsGentlyAndPeaksHalfWay) {
  const Swing s = a_step();
  check_swing(s);
  EXPECT_TRUE(swing_foot_at(s, 0.5).position_m.isApprox(s.from.position_m));
  EXPECT_TRUE(swing_foot_at(s, 2.0).position_m.isApprox(s.to.position_m));
  EXPECT_NEAR(swing_foot_at(s, 2.0).yaw_rad, 0.3, 1e-12);
  const FootPose middle = swing_foot_at(s, 1.16);
  EXPECT_NEAR(middle.position_m.z(), 0.025, 1e-12);
  EXPECT_NEAR(middle.position_m.x(), 0.06, 1e-12);
  // Velocity (central differences) near zero at both ends, in every coordinate.
  const double h = 1e-5;
  for (double t : {1.0 + h, 1.32 - h}) {
    const Eigen::Vector3d v =
        (swing_foot_at(s, t + h).position_m - swing_foot_at(s, t - h).position_m) / (2 * h);
    EXPECT_LT(v.norm(), 1e-3) << "at " << t;
  }
  // Forward all along: never back, never below the floor.
  double last_x = -1.0;
  for (int i = 0; i <= 100; ++i) {
    const FootPose p = swing_foot_at(s, 1.0 + 0.32 * i / 100.0);
    EXPECT_GE(p.position_m.x(), last_x);
    EXPECT_GE(p.position_m.z(), 0.0);
    last_x = p.position_m.x();
  }
}

TEST(SwingTrajectory, ABadSwingIsRefusedNamingWhatIsWrong) {
  Swing s = a_step();
  s.touchdown_s = s.lift_off_s;
  EXPECT_THROW(check_swing(s), std::invalid_argument);
  s = a_step();
  s.height_m = -0.01;
  EXPECT_THROW(check_swing(s), std::invalid_argument);
  s = a_step();
  s.to.position_m.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(check_swing(s), std::invalid_argument);
}

}  // namespace
}  // namespace naoloop::preview_walk
