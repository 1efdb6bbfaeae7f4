// The simulator's team channel: the sender always hears its own message, others lose it at the
// configured rate, deliveries wait for their cycle, the budget is counted and never exceeded.
#include "team/team_sim/team_relay.h"

#include <gtest/gtest.h>

#include <memory>
#include <thread>
#include <vector>

#include "team/spl/team_message.h"

namespace naoloop::team_sim {
namespace {

using namespace std::chrono_literals;

struct Team {
  std::vector<std::unique_ptr<spl::UdpSocket>> robots;
  std::vector<spl::Endpoint> ports;
  Team() {
    for (int p = 1; p <= 5; ++p) {
      robots.push_back(std::make_unique<spl::UdpSocket>(spl::Endpoint{"127.0.0.1", 0}));
      ports.push_back(robots.back()->local());
    }
  }
  void send(TeamRelay& relay, int player, std::uint16_t sequence) {
    spl::TeamMessage m;
    m.team = 5;
    m.player = static_cast<std::uint8_t>(player);
    m.sequence = sequence;
    ASSERT_TRUE(robots[player - 1]->send_to(relay.local(), spl::encode_team_message(m)));
  }
  int received(int player) {
    int n = 0;
    while (robots[player - 1]->receive(20ms)) ++n;
    return n;
  }
};

TEST(TeamRelay, TheSenderHearsItselfAndAtFullLossNobodyElseDoes) {
  TeamRelayConfig config;
  config.team = 5;
  config.loss_rate = 1.0;
  TeamRelay relay(config);
  Team team;
  relay.set_robots(team.ports);
  team.send(relay, 2, 0);
  std::this_thread::sleep_for(50ms);
  relay.collect(0);
  relay.deliver(0);
  EXPECT_EQ(team.received(2), 0);  // not before the next cycle
  relay.deliver(1);
  EXPECT_EQ(team.received(2), 1);
  for (const int p : {1, 3, 4, 5}) EXPECT_EQ(team.received(p), 0) << p;
  EXPECT_EQ(relay.lost(), 4);
}

TEST(TeamRelay, DelaysAndCountsTheBudgetAndDropsForeignMessages) {
  TeamRelayConfig config;
  config.team = 5;
  config.delay_cycles = 2;
  config.message_budget = 2;
  TeamRelay relay(config);
  Team team;
  relay.set_robots(team.ports);
  team.send(relay, 1, 0);
  team.send(relay, 3, 0);
  team.send(relay, 4, 0);  // beyond the budget
  spl::TeamMessage foreign;
  foreign.team = 6;
  foreign.player = 1;
  ASSERT_TRUE(team.robots[0]->send_to(relay.local(), spl::encode_team_message(foreign)));
  std::this_thread::sleep_for(50ms);
  relay.collect(10);
  relay.deliver(12);
  EXPECT_EQ(team.received(5), 0);
  relay.deliver(13);
  EXPECT_EQ(team.received(5), 2);
  EXPECT_EQ(relay.accepted(), 2);
  EXPECT_EQ(relay.over_budget(), 1);
  EXPECT_EQ(relay.budget_remaining(), 0);
  EXPECT_EQ(relay.drops().get(spl::DropReason::kForeignTeam), 1u);
}

}  // namespace
}  // namespace naoloop::team_sim
