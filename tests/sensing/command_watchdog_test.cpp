#include "sensing/command_watchdog.h"

#include <gtest/gtest.h>

#include <cmath>

namespace naoloop::sensing {
namespace {

constexpr double kCycleS = 0.012;

JointTargets targets(double position_rad, double stiffness) {
  JointTargets t;
  t.position_rad.fill(position_rad);
  t.stiffness.fill(stiffness);
  return t;
}

TEST(CommandWatchdog, HoldsTheInitialPoseUntilTheFirstCommand) {
  CommandWatchdog watchdog({0.3, 1.0}, kCycleS);
  const JointTargets initial = targets(0.1, 1.0);
  for (int k = 0; k < 500; ++k) {
    const JointTargets out = watchdog.on_no_command(initial);
    EXPECT_EQ(out.stiffness[0], 1.0);
    EXPECT_EQ(out.position_rad[0], 0.1);
  }
  EXPECT_EQ(watchdog.state(), CommandState::kWaitingForFirst);
}

TEST(CommandWatchdog, HoldsTheLastCommandThenRampsStiffnessToZeroOverTheRampTime) {
  const WatchdogParameters p{0.3, 1.0};
  CommandWatchdog watchdog(p, kCycleS);
  const JointTargets initial = targets(0.0, 1.0);
  watchdog.on_command(targets(0.5, 0.8));
  const int hold_cycles = static_cast<int>(std::lround(p.hold_s / kCycleS));
  const int ramp_cycles = static_cast<int>(std::ceil(p.ramp_s / kCycleS));  // 84: the ramp ends in cycle 109
  double previous = 0.8;
  for (int k = 1; k <= hold_cycles + ramp_cycles + 10; ++k) {
    const JointTargets out = watchdog.on_no_command(initial);
    EXPECT_EQ(out.position_rad[3], 0.5) << "the last targets are held, cycle " << k;
    if (k <= hold_cycles) {
      EXPECT_EQ(out.stiffness[3], 0.8) << k;
      EXPECT_EQ(watchdog.state(), CommandState::kHolding);
    } else if (k < hold_cycles + ramp_cycles) {
      const double expected = 0.8 * (1.0 - (k * kCycleS - p.hold_s) / p.ramp_s);
      EXPECT_NEAR(out.stiffness[3], expected, 1e-9) << k;
      EXPECT_LT(out.stiffness[3], previous) << k;
      EXPECT_EQ(watchdog.state(), CommandState::kRamping);
    } else {
      EXPECT_EQ(out.stiffness[3], 0.0) << k;
      EXPECT_EQ(watchdog.state(), CommandState::kLimp);
    }
    previous = out.stiffness[3];
  }
}

TEST(CommandWatchdog, ANewCommandEndsTheRampAtOnce) {
  CommandWatchdog watchdog({0.3, 1.0}, kCycleS);
  watchdog.on_command(targets(0.5, 1.0));
  for (int k = 0; k < 60; ++k) watchdog.on_no_command(targets(0.0, 1.0));
  ASSERT_EQ(watchdog.state(), CommandState::kRamping);
  const JointTargets out = watchdog.on_command(targets(0.2, 0.9));
  EXPECT_EQ(out.stiffness[0], 0.9);
  EXPECT_EQ(watchdog.state(), CommandState::kFollowing);
  EXPECT_EQ(watchdog.time_without_s(), 0.0);
}

}  // namespace
}  // namespace naoloop::sensing
