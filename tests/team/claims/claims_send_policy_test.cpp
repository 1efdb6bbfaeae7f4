// The claims send policy: a full bucket at the start, then the budget's pace; urgent events are
// repeated; relays wait for a token; nothing beyond the GameController's share.
#include "team/claims/claims_send_policy.h"

#include <gtest/gtest.h>

namespace naoloop::claims {
namespace {

TEST(ClaimsSendPolicy, SpendsAFullBucketThenKeepsTheBudgetsPace) {
  ClaimsSendPolicy policy;
  spl::MessageBudget budget(5);
  budget.update(100, 500.0);  // 100 messages for 500 s: 0.04 per second per robot
  int sent = 0;
  SendEvents urgent;
  urgent.urgent = true;
  for (int k = 0; k < 1000; ++k) {  // 100 s of urgent events every cycle
    const double t = 0.1 * k;
    if (policy.should_send(urgent, t, budget, 500.0 - t)) {
      policy.on_sent(t);
      budget.on_sent();
      ++sent;
    }
  }
  // A full bucket (burst) at the start plus about 100 s * 0.04 (the remaining budget shrinks as it
  // is spent).
  const double burst = ClaimsSendConfig{}.burst;
  EXPECT_GE(sent, burst + 2);
  EXPECT_LE(sent, burst + 5);
}

TEST(ClaimsSendPolicy, RepeatsAnUrgentMessageAndNeverExceedsTheShare) {
  ClaimsSendConfig config;
  config.repeat_after_s = {0.3, 0.9};
  ClaimsSendPolicy policy(config);
  spl::MessageBudget budget(5);
  budget.update(1000, 100.0);
  SendEvents none;
  SendEvents urgent;
  urgent.urgent = true;
  ASSERT_TRUE(policy.should_send(urgent, 0.0, budget, 100.0));
  policy.on_urgent(0.0);
  policy.on_sent(0.0);
  budget.on_sent();
  EXPECT_FALSE(policy.should_send(none, 0.2, budget, 99.8));  // min interval, repeat not due
  EXPECT_TRUE(policy.should_send(none, 0.3, budget, 99.7));   // the first repeat
  policy.on_sent(0.3);
  EXPECT_FALSE(policy.should_send(none, 0.8, budget, 99.2));
  EXPECT_TRUE(policy.should_send(none, 0.9, budget, 99.1));  // the second
  policy.on_sent(0.9);
  EXPECT_FALSE(policy.should_send(none, 5.0, budget, 95.0));  // nothing due before the heartbeat
  EXPECT_FALSE(policy.should_send(none, 20.8, budget, 79.2));
  EXPECT_TRUE(policy.should_send(none, 20.9, budget, 79.1));  // heartbeat, 20 s after the last
  spl::MessageBudget spent(5);
  spent.update(4, 100.0);  // a share of 0 per robot
  EXPECT_FALSE(policy.should_send(urgent, 30.0, spent, 70.0));
}

TEST(ClaimsSendPolicy, ARelayWaitsForAToken) {
  ClaimsSendPolicy policy;
  spl::MessageBudget budget(5);
  budget.update(50, 500.0);
  SendEvents urgent;
  urgent.urgent = true;
  double t = 0.0;
  while (policy.should_send(urgent, t, budget, 500.0)) {  // empty the bucket
    policy.on_sent(t);
    t += 0.3;
  }
  SendEvents relay;
  relay.relay = true;
  EXPECT_FALSE(policy.should_send(relay, t + 0.3, budget, 500.0));
  EXPECT_LT(policy.tokens(), 1.0);
}

}  // namespace
}  // namespace naoloop::claims
