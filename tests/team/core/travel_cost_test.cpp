// Travel-time cost: the trapezoidal profile, the turn, the uncertainty and the fallen penalty.
#include "team/core/travel_cost.h"

#include <gtest/gtest.h>

#include <cmath>

#include "team_test_helpers.h"

namespace naoloop::team {
namespace {

using testing::robot_at;

TEST(TravelCost, TrapezoidCruisesOnLongWalksAndNeverReachesFullSpeedOnShortOnes) {
  // v = 0.22, a = 0.3: cruising from d = v^2/a = 0.1613 m.
  EXPECT_NEAR(trapezoid_time_s(2.2, 0.22, 0.3), 10.0 + 0.22 / 0.3, 1e-12);
  EXPECT_NEAR(trapezoid_time_s(0.1, 0.22, 0.3), 2.0 * std::sqrt(0.1 / 0.3), 1e-12);
  EXPECT_DOUBLE_EQ(trapezoid_time_s(0.0, 0.22, 0.3), 0.0);
  // Continuous where the two pieces meet.
  const double d = 0.22 * 0.22 / 0.3;
  EXPECT_NEAR(trapezoid_time_s(d - 1e-9, 0.22, 0.3), trapezoid_time_s(d + 1e-9, 0.22, 0.3), 1e-6);
}

TEST(TravelCost, TurningAwayCostsTheTurnAtTheTurnSpeed) {
  TravelCostParameters p;
  p.pose_std_weight = 0.0;
  TeammateState facing = robot_at(2, 0, 0, 0.0);
  facing.pose_std_m = 0;
  TeammateState away = robot_at(2, 0, 0, M_PI);
  away.pose_std_m = 0;
  EXPECT_NEAR(travel_time_s(away, 2.0, 0.0, p) - travel_time_s(facing, 2.0, 0.0, p),
              M_PI / p.turn_speed_rad_s, 1e-9);
}

TEST(TravelCost, UncertaintyAndFallingMakeARobotSlower) {
  TravelCostParameters p;
  TeammateState sure = robot_at(2, 0, 0);
  sure.pose_std_m = 0.0;
  TeammateState unsure = sure;
  unsure.pose_std_m = 0.5;
  TeammateState fallen = sure;
  fallen.fallen = true;
  EXPECT_GT(travel_time_s(unsure, 3, 0, p), travel_time_s(sure, 3, 0, p));
  EXPECT_NEAR(travel_time_s(fallen, 3, 0, p) - travel_time_s(sure, 3, 0, p), p.fallen_penalty_s, 1e-9);
}

}  // namespace
}  // namespace naoloop::team
