#include <gtest/gtest.h>

#include <cmath>

#include "sim/simulated_robot.h"
#include "util/child_process.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;

TEST(ChildProcess, ReadsLinesAndReportsExitCode) {
  util::ChildProcess p({"/bin/sh", "-c", "echo one; echo two; exit 3"});
  EXPECT_EQ(p.read_line(2000ms).value_or(""), "one");
  EXPECT_EQ(p.read_line(2000ms).value_or(""), "two");
  EXPECT_FALSE(p.read_line(2000ms).has_value());
  EXPECT_EQ(p.wait(2000ms).value_or(-1), 3);
}

TEST(ChildProcess, StopEscalatesToKillForAProcessIgnoringTerm) {
  util::ChildProcess p({"/bin/sh", "-c", "trap '' TERM; echo ready; while true; do sleep 0.05; done"});
  ASSERT_EQ(p.read_line(2000ms).value_or(""), "ready");
  EXPECT_EQ(p.stop(SIGTERM, 200ms), 128 + SIGKILL);
  EXPECT_FALSE(p.running());
}

TEST(ChildProcess, ReadLineTimesOut) {
  util::ChildProcess p({"/bin/sleep", "5"});
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(p.read_line(100ms).has_value());
  EXPECT_LT(std::chrono::steady_clock::now() - start, 2s);
}

TEST(SimulatedRobot, JointReadingsAreQuantisedToTheTwelveBitEncoder) {
  sim::SimulatedRobot robot(5);
  const double step = 2.0 * M_PI / 4096.0;
  for (int cycle = 0; cycle < 10; ++cycle) {
    robot.step(0.01);
    for (double q : robot.read_joints().position_rad) {
      EXPECT_NEAR(std::remainder(q, step), 0.0, 1e-12);
    }
  }
}

TEST(SimulatedRobot, ReadingsDifferFromTruthByAHiddenOffsetOfAFewDegreesAtMost) {
  sim::SimulatedRobot robot(11);
  const auto truth = robot.true_joint_angles_rad();
  std::array<double, robot::kNumJoints> mean{};
  constexpr int kCycles = 200;
  for (int cycle = 0; cycle < kCycles; ++cycle) {
    robot.step(0.01);
    const auto q = robot.read_joints().position_rad;
    for (std::size_t i = 0; i < q.size(); ++i) mean[i] += q[i] / kCycles;
  }
  int offset_joints = 0;
  for (std::size_t i = 0; i < mean.size(); ++i) {
    const double offset = truth[i] - mean[i];
    EXPECT_LE(std::abs(offset), 3.1 * M_PI / 180.0);
    if (std::abs(offset) > 0.2 * M_PI / 180.0) ++offset_joints;
  }
  EXPECT_GE(offset_joints, 15);  // offsets are drawn per joint, most well above the encoder step
}

TEST(SimulatedRobot, SameSeedSameRobotDifferentSeedDifferentRobot) {
  sim::SimulatedRobot a(7), b(7), c(8);
  EXPECT_EQ(a.read_joints().position_rad, b.read_joints().position_rad);
  EXPECT_NE(a.read_joints().position_rad, c.read_joints().position_rad);
}

}  // namespace
}  // namespace naoloop
