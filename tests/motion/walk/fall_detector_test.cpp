// Fallen or upright, from the inertial board's tilt, with its hysteresis.
#include "motion/walk/fall_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace naoloop::walk {
namespace {

constexpr double kDt = 0.012;

// Holds one tilt for `seconds`; returns the state after.
bool hold(FallDetector& d, double roll_rad, double pitch_rad, double seconds) {
  bool fallen = d.fallen();
  for (double t = 0.0; t < seconds - 1e-9; t += kDt) fallen = d.update(roll_rad, pitch_rad, kDt);
  return fallen;
}

TEST(FallDetector, ARobotLyingOnItsBackForLongerThanTheDelayHasFallen) {
  FallDetector d;
  EXPECT_FALSE(hold(d, 0.0, 0.05, 2.0));   // a walk's lean
  EXPECT_FALSE(hold(d, 0.0, -1.4, 0.25));  // not yet 0.3 s
  EXPECT_TRUE(hold(d, 0.0, -1.4, 0.1));
  EXPECT_EQ(d.falls(), 1);
}

TEST(FallDetector, AStumblePastTheThresholdForLessThanTheDelayIsNoFall) {
  FallDetector d;
  for (int i = 0; i < 5; ++i) {
    EXPECT_FALSE(hold(d, 0.9, 0.0, 0.2));
    EXPECT_FALSE(hold(d, 0.1, 0.0, 0.1));
  }
  EXPECT_EQ(d.falls(), 0);
}

TEST(FallDetector, RollAndPitchTogetherTiltTheTorsoBeyondEitherAlone) {
  FallDetector d;
  // 35 deg each: cos(tilt) = cos^2(35 deg) = 0.67, a tilt of 48 deg.
  EXPECT_TRUE(hold(d, 0.61, 0.61, 0.5));
}

TEST(FallDetector, ARobotSetDownStandingIsUprightAfterASecondNotBefore) {
  FallDetector d;
  ASSERT_TRUE(hold(d, 1.5, 0.0, 1.0));
  EXPECT_TRUE(hold(d, 0.4, 0.0, 3.0));  // rocking on the floor, 23 deg: still lying
  EXPECT_TRUE(hold(d, 0.05, 0.0, 0.9));
  EXPECT_FALSE(hold(d, 0.05, 0.0, 0.15));
  EXPECT_EQ(d.falls(), 1);
  EXPECT_TRUE(hold(d, 0.0, 1.5, 0.5));  // and falls again
  EXPECT_EQ(d.falls(), 2);
}

TEST(FallDetector, NonFiniteAnglesLeaveTheStateAndBadParametersAreRefused) {
  FallDetector d;
  ASSERT_TRUE(hold(d, 1.5, 0.0, 1.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(hold(d, nan, 0.0, 5.0));
  EXPECT_TRUE(d.update(0.0, 0.0, nan));
  FallDetectorParameters p;
  p.upright_tilt_rad = 1.0;  // above the fallen tilt
  EXPECT_THROW(FallDetector{p}, std::invalid_argument);
  p = {};
  p.fallen_after_s = -1.0;
  EXPECT_THROW(FallDetector{p}, std::invalid_argument);
}

}  // namespace
}  // namespace naoloop::walk
