// The scripted walk: it keeps its speed limits, reaches its waypoints and applies kidnaps.
#include "localization/percept_sim/scripted_walk.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace naoloop::percept_sim {
namespace {

WalkScript square() {
  WalkScript s;
  s.name = "square";
  s.start = {0.0, 0.0, 0.0};
  s.waypoints = {{1.0, 0.0, 0.0}, {1.0, 1.0, 1.57}, {0.0, 1.0, 3.14}};
  s.duration_s = 40.0;
  return s;
}

TEST(ScriptedWalk, KeepsItsSpeedLimitsAndReachesItsWaypoints) {
  const WalkScript s = square();
  const std::vector<TruthSample> walk = simulate_walk(s);
  ASSERT_EQ(walk.size(), 401u);
  bool reached_second = false;
  for (std::size_t i = 1; i < walk.size(); ++i) {
    const double step_m = (walk[i].pose.position_m() - walk[i - 1].pose.position_m()).norm();
    EXPECT_LE(step_m, s.speed_mps * s.dt_s + 1e-12);
    EXPECT_LE(std::abs(field::wrap_angle_rad(walk[i].pose.theta_rad - walk[i - 1].pose.theta_rad)),
              s.turn_rad_s * s.dt_s + 1e-12);
    if ((walk[i].pose.position_m() - Eigen::Vector2d(1.0, 1.0)).norm() < 0.05) reached_second = true;
  }
  EXPECT_TRUE(reached_second);
}

TEST(ScriptedWalk, AKidnapCarriesTheRobotAndIsFlagged) {
  WalkScript s = square();
  s.kidnaps = {{10.0, {-2.0, -1.0, 1.0}}};
  const std::vector<TruthSample> walk = simulate_walk(s);
  int flagged = 0;
  for (const TruthSample& t : walk) {
    if (!t.kidnapped) continue;
    ++flagged;
    EXPECT_NEAR(t.t_s, 10.0, 1e-9);
    EXPECT_NEAR((t.pose.position_m() - Eigen::Vector2d(-2.0, -1.0)).norm(), 0.0, 1e-12);
  }
  EXPECT_EQ(flagged, 1);
}

TEST(ScriptedWalk, ABadScriptIsRefused) {
  WalkScript s = square();
  s.waypoints.clear();
  EXPECT_THROW(simulate_walk(s), std::invalid_argument);
  s = square();
  s.dt_s = 0.0;
  EXPECT_THROW(simulate_walk(s), std::invalid_argument);
}

}  // namespace
}  // namespace naoloop::percept_sim
