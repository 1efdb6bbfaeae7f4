// The message budget is never exceeded, whatever the robots' send attempts, and the send policy
// spends it on changes and heartbeats.
#include "team/spl/message_budget.h"

#include <gtest/gtest.h>

#include <random>

#include "team/spl/send_policy.h"

namespace naoloop::spl {
namespace {

TEST(MessageBudget, WithoutAGameControllerThereIsNoLimit) {
  MessageBudget b(5);
  EXPECT_FALSE(b.known());
  EXPECT_TRUE(b.allows_send());
}

TEST(MessageBudget, EachRobotSpendsAtMostItsShareBetweenAnnouncements) {
  MessageBudget b(5, 2);
  b.update(17, 100.0);  // (17 - 2) / 5 = 3 each
  int sent = 0;
  while (b.allows_send() && sent < 100) {
    b.on_sent();
    ++sent;
  }
  EXPECT_EQ(sent, 3);
  b.update(4, 100.0);  // fewer than one each: nobody sends
  EXPECT_FALSE(b.allows_send());
  b.update(0, 100.0);
  EXPECT_FALSE(b.allows_send());
  EXPECT_TRUE(std::isinf(b.pace_interval_s()));
}

TEST(MessageBudget, PaceMakesTheBudgetLastTheGame) {
  MessageBudget b(5);
  b.update(1200, 1200.0);
  EXPECT_DOUBLE_EQ(b.pace_interval_s(), 5.0);
}

// A GameController that counts the team's messages and announces the remainder every 0.5 s, and
// five robots that try to send as often as the policy lets them (every change): the team never
// sends more than the budget, and spends most of it.
TEST(MessageBudget, AFiveRobotTeamNeverExceedsTheBudget) {
  for (const int budget : {0, 3, 40, 300}) {
    std::vector<MessageBudget> budgets(5, MessageBudget(5));
    std::vector<SendPolicy> policies(5, SendPolicy(SendPolicyConfig{0.1, 0.5, 0.5, 0.5, 3.0}));
    std::mt19937 rng(budget);
    int remaining = budget;
    int sent = 0;
    const double game_s = 120.0;
    for (int step = 0; step < 1200; ++step) {
      const double t = step * 0.1;
      if (step % 5 == 0) {
        for (auto& b : budgets) b.update(remaining, game_s - t);
      }
      for (int r = 0; r < 5; ++r) {
        TeamMessage m;
        m.player = static_cast<std::uint8_t>(r + 1);
        m.intention = static_cast<std::uint8_t>(rng() % 9);  // changes all the time
        if (policies[r].should_send(m, t, budgets[r])) {
          policies[r].on_sent(m, t);
          budgets[r].on_sent();
          --remaining;
          ++sent;
        }
      }
      ASSERT_GE(remaining, 0) << "budget " << budget << " exceeded at t=" << t;
    }
    EXPECT_LE(sent, budget);
    if (budget >= 40) {
      EXPECT_GE(sent, budget * 6 / 10) << budget;
    }
  }
}

TEST(SendPolicy, SendsOnChangeAndHeartbeatButNeverFasterThanTheMinimumInterval) {
  SendPolicy p(SendPolicyConfig{0.5, 2.0, 0.5, 0.5, 10.0});
  MessageBudget b(1);
  TeamMessage m;
  EXPECT_TRUE(p.should_send(m, 0.0, b));  // nothing sent yet
  p.on_sent(m, 0.0);
  m.x_m = 1.0;                             // moved 1 m
  EXPECT_FALSE(p.should_send(m, 0.3, b));  // too soon
  EXPECT_TRUE(p.should_send(m, 1.0, b));
  p.on_sent(m, 1.0);
  EXPECT_FALSE(p.should_send(m, 2.9, b));  // unchanged, heartbeat not due
  EXPECT_TRUE(p.should_send(m, 3.1, b));   // heartbeat
  m.intention = 2;
  p.on_sent(m, 3.1);
  m.intention = 3;
  EXPECT_TRUE(p.should_send(m, 3.7, b));
  p.on_sent(m, 3.7);
  m.assignment_hash = 0x1234;  // the sender's decision changed: a change, as the header says
  EXPECT_TRUE(p.should_send(m, 4.3, b));
}

TEST(SendPolicy, WithABudgetItWaitsForATokenOfThePace) {
  SendPolicy p(SendPolicyConfig{0.1, 0.5, 0.5, 0.5, 1.0});
  MessageBudget b(5);
  b.update(100, 100.0);  // a message per 5 s per robot
  TeamMessage m;
  EXPECT_TRUE(p.should_send(m, 0.0, b));
  p.on_sent(m, 0.0);
  m.intention = 1;
  EXPECT_FALSE(p.should_send(m, 4.0, b));
  EXPECT_TRUE(p.should_send(m, 5.1, b));
}

}  // namespace
}  // namespace naoloop::spl
