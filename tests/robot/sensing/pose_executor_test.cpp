// The LoLA backend's calibration pose executor: the joint speed, the approach point passed without
// settling, settling once at the target.
#include "robot/sensing/pose_executor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace naoloop::sensing {
namespace {

constexpr double kCycleS = 0.012;
const std::size_t kYaw = robot::index(robot::Joint::kHeadYaw);

// Steps until settled (the measured angles follow the targets at once); returns the seconds and
// HeadYaw's lowest target on the way.
std::pair<double, double> run_until_settled(PoseExecutor& executor) {
  std::array<double, robot::kNumJoints> measured{};
  double t = 0.0, lowest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 2000 && executor.moving(); ++k) {
    measured = executor.step(measured).position_rad;
    lowest = std::min(lowest, measured[kYaw]);
    t += kCycleS;
  }
  return {t, lowest};
}

TEST(PoseExecutor, GoesStraightAtTheHeadSpeedAndSettlesOnce) {
  PoseExecutor executor({}, kCycleS);
  std::array<double, robot::kNumJoints> target{};
  target[kYaw] = 0.12;
  executor.move_to(target, {});
  const auto [seconds, lowest] = run_until_settled(executor);
  EXPECT_FALSE(executor.moving());
  EXPECT_EQ(lowest, 0.0144);                            // the first cycle's step at 1.2 rad/s
  EXPECT_NEAR(seconds, 0.12 / 1.2 + 0.6, 2 * kCycleS);  // then settle_s
}

TEST(PoseExecutor, ThroughTheApproachPointWithoutSettlingThere) {
  PoseExecutor executor({}, kCycleS);
  std::array<double, robot::kNumJoints> from{}, target{}, approach{};
  from[kYaw] = 0.2;
  target[kYaw] = 0.1;
  approach[kYaw] = 0.035;  // from 2 deg below
  executor.move_to(target, from, approach);
  const auto [seconds, lowest] = run_until_settled(executor);
  EXPECT_NEAR(lowest, 0.1 - 0.035, 1e-12);
  EXPECT_NEAR(seconds, (0.135 + 0.035) / 1.2 + 0.6, 2 * kCycleS);
  std::array<double, robot::kNumJoints> measured{};
  measured[kYaw] = 0.1;
  EXPECT_NEAR(executor.step(measured).position_rad[kYaw], 0.1, 1e-12);
}

TEST(PoseExecutor, ANonFiniteTargetOrApproachIsRefusedNamingTheJoint) {
  PoseExecutor executor({}, kCycleS);
  std::array<double, robot::kNumJoints> target{}, approach{};
  approach[kYaw] = std::numeric_limits<double>::quiet_NaN();
  try {
    executor.move_to(target, {}, approach);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("HeadYaw"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(executor.active());
}

}  // namespace
}  // namespace naoloop::sensing
