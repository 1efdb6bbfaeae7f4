// The synchronisation metrics on hand-made cycles.
#include "team/team_sim/sync_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace naoloop::team_sim {
namespace {

using team::Assignment;
using team::GameState;
using team::Role;

using Decisions = std::array<std::optional<Assignment>, 6>;

Assignment with(std::array<Role, 6> roles) {
  Assignment a;
  a.role_of_player = roles;
  return a;
}

const std::array<Role, 6> kA = {Role::kNone,     Role::kGoalKeeper, Role::kLeader,
                                Role::kDefender, Role::kSupporter,  Role::kForward};
const std::array<Role, 6> kB = {Role::kNone,   Role::kGoalKeeper, Role::kDefender,
                                Role::kLeader, Role::kSupporter,  Role::kForward};

Decisions all(const Assignment& a) {
  Decisions d;
  for (int p = 1; p <= 5; ++p) d[static_cast<std::size_t>(p)] = a;
  return d;
}

team::GameInfo game(GameState s) {
  team::GameInfo g;
  g.state = s;
  g.secs_since_playing = 60;
  return g;
}

TEST(SyncMetrics, CountsTheCyclesInWhichEveryoneAgrees) {
  SyncMetricsRecorder r(0.1);
  WorldTruth truth;
  for (int k = 0; k < 30; ++k) r.record(game(GameState::kPlaying), all(with(kA)), truth);
  Decisions split = all(with(kA));
  split[3] = with(kB);  // player 3 thinks it leads: two Leaders claimed
  for (int k = 0; k < 10; ++k) r.record(game(GameState::kPlaying), split, truth);
  const SyncMetrics m = r.finish(50, 200);
  EXPECT_NEAR(m.sync_rate, 30.0 / 40.0, 1e-12);
  EXPECT_EQ(m.cycles_two_leaders, 10);
  EXPECT_EQ(m.cycles_without_leader, 0);
  EXPECT_NEAR(m.budget_used, 0.25, 1e-12);
}

TEST(SyncMetrics, InitialAndPenalisedRobotsAreNotCounted) {
  SyncMetricsRecorder r(0.1);
  WorldTruth truth;
  Decisions split = all(with(kA));
  split[3] = with(kB);
  for (int k = 0; k < 10; ++k) r.record(game(GameState::kInitial), split, truth);
  split[3].reset();  // penalised: out of play
  for (int k = 0; k < 10; ++k) r.record(game(GameState::kPlaying), split, truth);
  const SyncMetrics m = r.finish(0, 1);
  EXPECT_EQ(m.cycles_counted, 10);
  EXPECT_DOUBLE_EQ(m.sync_rate, 1.0);
}

TEST(SyncMetrics, FlickerCountsRoleChangesButNotThoseOfAStateChange) {
  SyncMetricsRecorder r(0.1, 1.0);
  WorldTruth truth;
  for (int k = 0; k < 20; ++k) r.record(game(GameState::kReady), all(with(kA)), truth);
  for (int k = 0; k < 600; ++k) {  // one minute of PLAYING
    // At the state change the team re-assigns (not counted); then players 2 and 3 swap twice.
    const bool b = k < 300 || k >= 330;
    r.record(game(GameState::kPlaying), all(with(b ? kB : kA)), truth);
  }
  const SyncMetrics m = r.finish(0, 1);
  // 2 changes each for players 2 and 3 inside the minute; 5 robots in play for 62 s.
  EXPECT_NEAR(m.flicker_per_min, 4.0 / (5 * 62.0 / 60.0), 1e-9);
  EXPECT_EQ(m.aba_oscillations, 2);  // B -> A -> B within 3 s, for each of the two
}

TEST(SyncMetrics, TwoKeepersAndNoLeader) {
  SyncMetricsRecorder r(0.1);
  WorldTruth truth;
  std::array<Role, 6> no_leader = kA;
  no_leader[2] = Role::kGoalKeeper;  // player 2 claims the goal as well
  Decisions d;
  for (int p = 1; p <= 5; ++p) d[static_cast<std::size_t>(p)] = with(p == 2 ? no_leader : kA);
  d[1] = with(no_leader);
  for (int k = 0; k < 5; ++k) r.record(game(GameState::kPlaying), d, truth);
  const SyncMetrics m = r.finish(0, 1);
  EXPECT_EQ(m.cycles_two_keepers, 5);
  EXPECT_EQ(m.cycles_without_leader, 5);
}

TEST(SyncMetrics, TheLeadersTimeToTheBall) {
  SyncMetricsRecorder r(0.1);
  WorldTruth truth;
  truth.ball_x_m = 1.0;
  truth.ours[2].pose = {-1.0, 0.0, 0.0};
  for (int k = 0; k < 100; ++k) {
    if (k == 49) truth.ours[2].pose = {0.9, 0.0, 0.0};  // reaches the ball after 5 s
    r.record(game(GameState::kPlaying), all(with(kA)), truth);
  }
  const SyncMetrics m = r.finish(0, 1);
  EXPECT_EQ(m.leader_episodes, 1);
  EXPECT_NEAR(m.leader_time_to_ball_s, 4.9, 1e-9);
}

}  // namespace
}  // namespace naoloop::team_sim
