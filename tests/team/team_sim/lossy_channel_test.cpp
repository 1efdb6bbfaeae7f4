// The team channel model: loss per receiver, delay, the sender hears itself, the budget holds.
#include "team/team_sim/lossy_channel.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace naoloop::team_sim {
namespace {

team::TeammateState state_of(int player) {
  team::TeammateState s;
  s.player = player;
  return s;
}

TEST(LossyChannel, WithoutLossEveryRobotHearsEveryMessageAfterTheDelay) {
  ChannelConfig c;
  c.delay_cycles = 2;
  LossyChannel channel(c);
  ASSERT_TRUE(channel.send(3, state_of(3), 10));
  for (int p = 1; p <= 5; ++p) EXPECT_TRUE(channel.deliver(p, 11).empty());
  for (int p = 1; p <= 5; ++p) {
    const auto got = channel.deliver(p, 12);
    ASSERT_EQ(got.size(), 1u) << "player " << p;
    EXPECT_EQ(got[0].sender, 3);
    EXPECT_EQ(got[0].sent_cycle, 10u);
  }
  for (int p = 1; p <= 5; ++p) EXPECT_TRUE(channel.deliver(p, 13).empty());  // taken once
}

TEST(LossyChannel, AtFullLossOnlyTheSenderHearsItself) {
  ChannelConfig c;
  c.loss_rate = 1.0;
  LossyChannel channel(c);
  channel.send(2, state_of(2), 0);
  EXPECT_EQ(channel.deliver(2, 0).size(), 1u);
  for (int p : {1, 3, 4, 5}) EXPECT_TRUE(channel.deliver(p, 0).empty());
  EXPECT_EQ(channel.lost(), 4);
}

TEST(LossyChannel, LosesTheConfiguredFractionPerReceiverAndRepeatsForASeed) {
  ChannelConfig c;
  c.loss_rate = 0.3;
  c.message_budget = 100000;
  c.seed = 5;
  LossyChannel a(c), b(c);
  int received = 0;
  for (std::uint64_t k = 0; k < 2000; ++k) {
    a.send(1, state_of(1), k);
    b.send(1, state_of(1), k);
    const auto got_a = a.deliver(4, k);
    const auto got_b = b.deliver(4, k);
    EXPECT_EQ(got_a.size(), got_b.size());
    received += static_cast<int>(got_a.size());
  }
  EXPECT_NEAR(received / 2000.0, 0.7, 0.04);
}

TEST(LossyChannel, RefusesSendsBeyondTheBudget) {
  ChannelConfig c;
  c.message_budget = 3;
  LossyChannel channel(c);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(channel.send(1, state_of(1), static_cast<std::uint64_t>(i)));
  EXPECT_FALSE(channel.send(2, state_of(2), 3));
  EXPECT_EQ(channel.sent(), 3);
  EXPECT_EQ(channel.refused(), 1);
  EXPECT_EQ(channel.budget_remaining(), 0);
}

TEST(LossyChannel, RejectsABadConfiguration) {
  ChannelConfig c;
  c.loss_rate = 1.5;
  EXPECT_THROW(LossyChannel{c}, std::invalid_argument);
  c.loss_rate = 0.0;
  c.delay_cycles = -1;
  EXPECT_THROW(LossyChannel{c}, std::invalid_argument);
}

}  // namespace
}  // namespace naoloop::team_sim
