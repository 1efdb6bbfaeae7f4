// The in-process team: it agrees fully without loss, agrees less as loss grows, never exceeds the
// message budget, plays the Palang kick-off, and repeats for a seed.
#include "team/team_sim/in_process_run.h"

#include <gtest/gtest.h>

namespace naoloop::team_sim {
namespace {

using team::AssignmentMethod;

InProcessConfig config(AssignmentMethod method, double loss, std::uint64_t seed, double duration_s = 100.0) {
  InProcessConfig c;
  c.method = method;
  c.world.seed = seed;
  c.world.opponents = true;
  c.world.script = default_script(duration_s);
  c.channel.loss_rate = loss;
  c.channel.message_budget = -1;
  c.channel.seed = seed + 100;
  return c;
}

class InProcess : public ::testing::TestWithParam<AssignmentMethod> {};

TEST_P(InProcess, AgreesEveryCycleWithoutLoss) {
  for (std::uint64_t seed : {1u, 2u}) {
    const SyncMetrics m = run_in_process(config(GetParam(), 0.0, seed)).metrics;
    EXPECT_DOUBLE_EQ(m.sync_rate, 1.0) << "seed " << seed;
    EXPECT_EQ(m.cycles_two_leaders, 0);
    EXPECT_EQ(m.cycles_two_keepers, 0);
    // The GameController's packets come twice a second: a penalised Leader is replaced at the next one.
    EXPECT_LE(m.cycles_without_leader, 5);
    EXPECT_GT(m.cycles_counted, 500);
  }
}

TEST_P(InProcess, AgreesLessAsLossGrows) {
  double at0 = 0, at30 = 0, at70 = 0;
  for (std::uint64_t seed : {1u, 2u}) {
    at0 += run_in_process(config(GetParam(), 0.0, seed)).metrics.sync_rate;
    at30 += run_in_process(config(GetParam(), 0.3, seed)).metrics.sync_rate;
    at70 += run_in_process(config(GetParam(), 0.7, seed)).metrics.sync_rate;
  }
  EXPECT_LT(at30, at0);
  EXPECT_LT(at70, at30);
}

TEST_P(InProcess, NeverExceedsTheMessageBudget) {
  for (double loss : {0.0, 0.5}) {
    InProcessConfig c = config(GetParam(), loss, 3);
    InProcessTeam team(c);
    while (!team.finished()) {
      team.step();
      ASSERT_LE(team.channel().sent(), team.channel().budget());
    }
    EXPECT_EQ(team.channel().refused(), 0);   // the policy never even tries
    EXPECT_EQ(team.channel().budget(), 100);  // 1 message per second of the run
    EXPECT_GT(team.metrics().budget_used, 0.8);
  }
}

TEST_P(InProcess, ThePenalisedKeeperIsNotReplaced) {
  InProcessConfig c = config(GetParam(), 0.0, 1);
  InProcessTeam team(c);
  int cycles_keeper_penalised = 0;
  while (!team.finished()) {
    team.step();
    if (!team.world().truth().ours[1].penalised) continue;
    ++cycles_keeper_penalised;
    for (int p = 2; p <= 5; ++p) {
      const auto& d = team.decisions()[static_cast<std::size_t>(p)];
      if (d) {
        ASSERT_NE(d->role_of_player[static_cast<std::size_t>(p)], team::Role::kGoalKeeper);
      }
    }
  }
  EXPECT_GT(cycles_keeper_penalised, 100);
}

TEST_P(InProcess, KicksOffWithAPassToPalang) {
  const InProcessResult r = run_in_process(config(GetParam(), 0.0, 1, 120.0));
  ASSERT_TRUE(r.end_of_ready);
  ASSERT_TRUE(r.early_playing);
  int palang = 0;
  for (int p = 1; p <= 5; ++p)
    palang += r.end_of_ready->claimed[static_cast<std::size_t>(p)] == team::Role::kPalang;
  EXPECT_EQ(palang, 1);
  int palang_playing = 0;
  for (int p = 1; p <= 5; ++p) {
    if (r.early_playing->claimed[static_cast<std::size_t>(p)] != team::Role::kPalang) continue;
    ++palang_playing;
    EXPECT_GT(r.early_playing->target[static_cast<std::size_t>(p)].x_m, 0.0);  // in the opponent half
  }
  EXPECT_EQ(palang_playing, 1);
  // The first kick of our kick-off is the pass.
  InProcessConfig c = config(GetParam(), 0.0, 1, 120.0);
  InProcessTeam team(c);
  while (!team.finished() && team.world().truth().kicks == 0) team.step();
  EXPECT_EQ(team.world().truth().passes, 1);
}

TEST_P(InProcess, RepeatsForASeed) {
  const SyncMetrics a = run_in_process(config(GetParam(), 0.3, 4, 60.0)).metrics;
  const SyncMetrics b = run_in_process(config(GetParam(), 0.3, 4, 60.0)).metrics;
  EXPECT_DOUBLE_EQ(a.sync_rate, b.sync_rate);
  EXPECT_DOUBLE_EQ(a.flicker_per_min, b.flicker_per_min);
  EXPECT_EQ(a.messages_sent, b.messages_sent);
}

// The claims method (common/team/claims) in the same world: whole agreement without loss; a
// penalised keeper replaced by the player the GameController names; claims that stay valid more
// often than the TaskAssigner methods' under loss; the budget never exceeded.
TEST(InProcessClaims, AgreesWithoutLossAndReplacesThePenalisedKeeperAsTheGameControllerSays) {
  InProcessConfig c = config(AssignmentMethod::kClaims, 0.0, 1);
  InProcessTeam team(c);
  int named = 0, in_goal = 0;
  while (!team.finished()) {
    team.step();
    if (!team.world().truth().ours[1].penalised) continue;
    const int keeper = team.world().truth().goalkeeper;
    ASSERT_NE(keeper, 1);
    ++named;
    const auto& d = team.decisions()[static_cast<std::size_t>(keeper)];
    if (d && d->role_of_player[static_cast<std::size_t>(keeper)] == team::Role::kGoalKeeper) ++in_goal;
  }
  EXPECT_GT(named, 100);
  EXPECT_GT(in_goal, named - 10);  // from the GameController's next packet on
  const SyncMetrics m = team.metrics();
  EXPECT_DOUBLE_EQ(m.sync_rate, 1.0);
  EXPECT_EQ(m.cycles_two_leaders, 0);
  EXPECT_EQ(m.cycles_two_keepers, 0);
  EXPECT_EQ(m.budget_exceeded, 0);
  EXPECT_GT(m.validity.valid_claims_rate, 0.97);
}

TEST(InProcessClaims, StayValidMoreOftenThanTheTaskAssignerUnderLoss) {
  double claims = 0, posts_roles = 0;
  for (std::uint64_t seed : {1u, 2u}) {
    const SyncMetrics a = run_in_process(config(AssignmentMethod::kClaims, 0.3, seed)).metrics;
    const SyncMetrics b = run_in_process(config(AssignmentMethod::kPostsRoles, 0.3, seed)).metrics;
    EXPECT_EQ(a.budget_exceeded, 0);
    EXPECT_DOUBLE_EQ(a.bytes_per_message, 42.0);
    EXPECT_DOUBLE_EQ(b.bytes_per_message, 27.0);
    claims += a.validity.valid_claims_rate;
    posts_roles += b.validity.valid_claims_rate;
  }
  EXPECT_GT(claims, posts_roles + 0.2);
}

INSTANTIATE_TEST_SUITE_P(Team, InProcess,
                         ::testing::Values(AssignmentMethod::kPostsRoles, AssignmentMethod::kAuction),
                         [](const auto& info) { return std::string(team::method_name(info.param)); });

}  // namespace
}  // namespace naoloop::team_sim
