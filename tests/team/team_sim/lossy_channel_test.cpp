// The team channel model: loss per receiver, delay (the next cycle at the earliest), the sender
// hears itself, the budget holds; the GameController's packets go through the same model.
#include "team/team_sim/lossy_channel.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "team/team_sim/game_controller_feed.h"

namespace naoloop::team_sim {
namespace {

std::vector<std::uint8_t> state_of(int player) { return {static_cast<std::uint8_t>(player), 7, 7}; }

TEST(LossyChannel, WithoutLossEveryRobotHearsEveryMessageAfterTheDelay) {
  ChannelConfig c;
  c.delay_cycles = 2;
  LossyChannel channel(c);
  ASSERT_TRUE(channel.send(3, state_of(3), 10));
  for (int p = 1; p <= 5; ++p) EXPECT_TRUE(channel.deliver(p, 12).empty());
  for (int p = 1; p <= 5; ++p) {
    const auto got = channel.deliver(p, 13);
    ASSERT_EQ(got.size(), 1u) << "player " << p;
    EXPECT_EQ(got[0].sender, 3);
    EXPECT_EQ(got[0].sent_cycle, 10u);
    EXPECT_EQ(got[0].bytes, state_of(3));
  }
  for (int p = 1; p <= 5; ++p) EXPECT_TRUE(channel.deliver(p, 14).empty());  // taken once
  EXPECT_EQ(channel.bytes_sent(), 3);
}

TEST(LossyChannel, AtFullLossOnlyTheSenderHearsItself) {
  ChannelConfig c;
  c.loss_rate = 1.0;
  LossyChannel channel(c);
  channel.send(2, state_of(2), 0);
  EXPECT_EQ(channel.deliver(2, 1).size(), 1u);
  for (int p : {1, 3, 4, 5}) EXPECT_TRUE(channel.deliver(p, 1).empty());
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
    const auto got_a = a.deliver(4, k + 1);
    const auto got_b = b.deliver(4, k + 1);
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

TEST(GameControllerFeed, SendsTwiceASecondAndLosesAtTheChannelsRate) {
  GameScript script = default_script(200.0);
  GameControllerModel gc(script);
  GameControllerFeedConfig c;
  c.loss_rate = 0.3;
  c.seed = 3;
  GameControllerFeed feed(c);
  int received = 0;
  for (std::uint64_t k = 0; k < 2000; ++k) {
    const double t = 0.1 * static_cast<double>(k);
    gc.advance(t, false, false);
    const auto got = feed.step(gc, t, k, 77);
    for (int p = 1; p <= 5; ++p) {
      const auto& bytes = got[static_cast<std::size_t>(p)];
      if (!bytes) continue;
      ++received;
      const auto parsed = spl::parse_game_control(*bytes, kOurTeam);
      ASSERT_TRUE(parsed.ok);
      EXPECT_EQ(parsed.value.team(kOurTeam)->message_budget, 77);
      EXPECT_EQ(parsed.value.team(kOurTeam)->goalkeeper, gc.goalkeeper());
    }
  }
  EXPECT_EQ(feed.packets(), 400);
  EXPECT_NEAR(received / 2000.0, 0.7, 0.04);
}

TEST(GameControllerFeed, NamesASubstituteKeeperWhilePlayerOneIsPenalised) {
  GameScript script;
  script.duration_s = 100.0;
  GameEvent penalty;
  penalty.time_s = 10.0;
  penalty.kind = GameEventKind::kPenalty;
  penalty.player = 1;
  penalty.duration_s = 20.0;
  script.events.push_back(penalty);
  GameControllerModel gc(script);
  EXPECT_EQ(gc.goalkeeper(), 1);
  gc.advance(15.0, false, false);
  EXPECT_EQ(gc.goalkeeper(), 2);
  EXPECT_EQ(game_control_packet(gc, 15.0, 10, 100.0, 0).teams[0].players[0].penalty, 4);
  gc.advance(31.0, false, false);
  EXPECT_EQ(gc.goalkeeper(), 1);
}

// A team of three on the field: the GameController shows players 4 and 5 as substitutes (penalty
// 14), so every robot cuts the formation's tasks to the players it has; the opponents keep theirs.
TEST(GameControllerFeed, PlayersAfterTheTeamOnTheFieldAreSubstitutes) {
  GameScript script;
  script.duration_s = 100.0;
  const GameControllerModel gc(script);
  const auto packet = game_control_packet(gc, 5.0, 10, 100.0, 0, kOurTeam, 3);
  for (int p = 0; p < 3; ++p)
    EXPECT_EQ(packet.teams[0].players[static_cast<std::size_t>(p)].penalty, 0) << p + 1;
  for (int p = 3; p < 5; ++p)
    EXPECT_EQ(packet.teams[0].players[static_cast<std::size_t>(p)].penalty, 14) << p + 1;
  for (int p = 0; p < 5; ++p)
    EXPECT_EQ(packet.teams[1].players[static_cast<std::size_t>(p)].penalty, 0) << p + 1;
  GameControllerFeedConfig config;
  config.our_players = 3;
  GameControllerFeed feed(config, 3);
  const auto bytes = feed.step(gc, 0.0, 0, 10)[1];
  ASSERT_TRUE(bytes.has_value());
  const auto parsed = spl::parse_game_control(*bytes, kOurTeam);
  ASSERT_TRUE(parsed.ok);
  EXPECT_EQ(parsed.value.teams[0].players[3].penalty, 14);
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
