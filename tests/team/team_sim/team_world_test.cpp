// The kinematic world: speed and turn limits, kicks and passes, the ball stopping, penalties, the
// noisy perception, and repeatability.
#include "team/team_sim/team_world.h"

#include <gtest/gtest.h>

#include <cmath>

namespace naoloop::team_sim {
namespace {

using team::GameState;
using team::Role;

GameScript playing_from_start(double duration_s, bool our_kickoff) {
  GameScript s;
  s.duration_s = duration_s;
  s.events = {{0.0, GameEventKind::kState, GameState::kPlaying, our_kickoff, 0, false, 0.0}};
  return s;
}

TEST(TeamWorld, RobotsRespectTheWalkingSpeedAndTurnLimits) {
  WorldConfig c;
  c.script = playing_from_start(30.0, true);
  TeamWorld world(c);
  TeamDecisions d{};
  d[3] = {Role::kDefender, {3.0, 2.0, 0.0}};
  team::Pose2 previous = world.truth().ours[3].pose;
  for (int k = 0; k < 200; ++k) {
    world.step(d);
    const team::Pose2 now = world.truth().ours[3].pose;
    EXPECT_LE(std::hypot(now.x_m - previous.x_m, now.y_m - previous.y_m), c.max_speed_mps * c.cycle_s + 1e-9);
    EXPECT_LE(std::abs(std::remainder(now.theta_rad - previous.theta_rad, 2 * M_PI)),
              c.turn_speed_rad_s * c.cycle_s + 1e-9);
    previous = now;
  }
  EXPECT_GT(std::hypot(previous.x_m - (-2.0), previous.y_m - (-3.0)), 3.0);  // it did walk
}

TEST(TeamWorld, TheLeaderPassesToPalangAfterOurKickoffAndTheBallStops) {
  WorldConfig c;
  c.script = playing_from_start(60.0, true);
  TeamWorld world(c);
  TeamDecisions d{};
  d[2] = {Role::kLeader, {0, 0, 0}};
  d[3] = {Role::kPalang, {2.02, -1.2, 0.0}};
  while (!world.finished() && world.truth().kicks == 0) world.step(d);
  EXPECT_EQ(world.truth().passes, 1);
  d[2] = {Role::kDefender, {-3.0, 0.3, 0.0}};
  for (int k = 0; k < 150; ++k) world.step(d);  // 15 s: a 2.2 m/s ball stops within 7 s
  EXPECT_DOUBLE_EQ(std::hypot(world.truth().ball_vx_mps, world.truth().ball_vy_mps), 0.0);
  EXPECT_TRUE(c.field.inside(world.truth().ball_x_m, world.truth().ball_y_m));
}

TEST(TeamWorld, OnTheirKickoffWeWaitUntilTheyKick) {
  WorldConfig c;
  c.script = playing_from_start(30.0, false);
  TeamWorld world(c);
  TeamDecisions d{};
  d[2] = {Role::kLeader, {0, 0, 0}};
  for (int k = 0; k < 95; ++k) world.step(d);  // 9.5 s, no opponents to kick
  EXPECT_EQ(world.truth().kicks, 0);
}

TEST(TeamWorld, APenalisedRobotLeavesTheFieldAndKnowsIt) {
  WorldConfig c;
  c.script = playing_from_start(60.0, true);
  c.script.events.push_back({5.0, GameEventKind::kPenalty, GameState::kPlaying, true, 4, false, 10.0});
  TeamWorld world(c);
  TeamDecisions d{};
  for (int k = 0; k < 60; ++k) world.step(d);
  EXPECT_TRUE(world.truth().ours[4].penalised);
  EXPECT_GT(std::abs(world.truth().ours[4].pose.y_m), c.field.half_width_m());
  EXPECT_TRUE(world.perception(4).penalised);
  EXPECT_FALSE(world.perception(4).ball_seen && world.perception(4).ball_age_s == 0.0);
  for (int k = 0; k < 100; ++k) world.step(d);
  EXPECT_FALSE(world.perception(4).penalised);
}

TEST(TeamWorld, PerceptionIsNoisyAroundTheTruth) {
  WorldConfig c;
  c.script = playing_from_start(400.0, true);
  TeamWorld world(c);
  TeamDecisions d{};
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int k = 0; k < 3000; ++k) {
    world.step(d);
    const double e = world.perception(2).pose.x_m - world.truth().ours[2].pose.x_m;
    sum += e;
    sum2 += e * e;
    ++n;
  }
  const double std_m = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  EXPECT_GT(std_m, 0.3 * c.localisation_std_m);
  EXPECT_LT(std_m, 2.0 * c.localisation_std_m);
  EXPECT_DOUBLE_EQ(world.perception(2).pose_std_m, c.localisation_std_m);
}

TEST(TeamWorld, TheSameSeedGivesTheSameGame) {
  WorldConfig c;
  c.opponents = true;
  c.script = playing_from_start(60.0, true);
  TeamWorld a(c), b(c);
  TeamDecisions d{};
  d[2] = {Role::kLeader, {0, 0, 0}};
  for (int k = 0; k < 400; ++k) {
    a.step(d);
    b.step(d);
  }
  EXPECT_DOUBLE_EQ(a.truth().ball_x_m, b.truth().ball_x_m);
  EXPECT_DOUBLE_EQ(a.perception(3).pose.y_m, b.perception(3).pose.y_m);
  EXPECT_GT(a.truth().kicks, 0);
}

}  // namespace
}  // namespace naoloop::team_sim
