// The send policy: heartbeat, on change, and the budget never exceeded.
#include "team/team_sim/send_policy.h"

#include <gtest/gtest.h>

#include <random>

namespace naoloop::team_sim {
namespace {

team::TeammateState at(double x_m) {
  team::TeammateState s;
  s.player = 2;
  s.pose.x_m = x_m;
  return s;
}

TEST(SendPolicy, SendsFirstThenOnHeartbeat) {
  SendPolicy policy;
  EXPECT_TRUE(policy.should_send(at(0), 0.0, 1000, 100.0));
  policy.sent(at(0), 0.0);
  EXPECT_FALSE(policy.should_send(at(0), 3.0, 1000, 97.0));
  EXPECT_TRUE(policy.should_send(at(0), 6.0, 1000, 94.0));
}

TEST(SendPolicy, SendsOnChangeWhileTheBudgetCoversTheHeartbeats) {
  SendPolicy policy;
  policy.sent(at(0), 0.0);
  EXPECT_FALSE(policy.should_send(at(0.2), 2.0, 1000, 100.0));  // no change worth a message
  EXPECT_TRUE(policy.should_send(at(1.5), 2.0, 1000, 100.0));   // moved 1.5 m
  team::TeammateState fallen = at(0);
  fallen.fallen = true;
  EXPECT_TRUE(policy.should_send(fallen, 2.0, 1000, 100.0));
  // 5 robots x 100 s / 6 s = 84 heartbeats still needed: no room for a change message.
  EXPECT_FALSE(policy.should_send(fallen, 2.0, 84, 100.0));
  EXPECT_FALSE(policy.should_send(fallen, 0.5, 1000, 100.0));  // too soon after the last
}

TEST(SendPolicy, NeverSendsWithoutBudget) {
  SendPolicy policy;
  EXPECT_FALSE(policy.should_send(at(0), 0.0, 0, 100.0));
}

TEST(SendPolicy, FiveRobotsThatAlwaysChangeStayInsideTheBudget) {
  const double game_s = 600.0, cycle_s = 0.1;
  int budget_left = 600;
  std::array<SendPolicy, 5> robots;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> x(-4, 4);
  for (int k = 0; k * cycle_s < game_s; ++k) {
    const double t = k * cycle_s;
    for (SendPolicy& r : robots) {
      const team::TeammateState s = at(x(rng));  // every cycle a large change
      if (r.should_send(s, t, budget_left, game_s - t)) {
        ASSERT_GT(budget_left, 0);
        --budget_left;
        r.sent(s, t);
      }
    }
  }
  EXPECT_GE(budget_left, 0);
  EXPECT_LT(budget_left, 60);  // and it is used, not hoarded
}

}  // namespace
}  // namespace naoloop::team_sim
