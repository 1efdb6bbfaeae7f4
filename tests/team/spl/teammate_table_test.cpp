// What a robot keeps of its team's messages: newest per player, stale sequence numbers dropped
// (also across the uint16 wrap), a restarted sender accepted again, ages and penalties applied.
#include "team/team_coordination/teammate_table.h"

#include <gtest/gtest.h>

namespace naoloop::team_coordination {
namespace {

spl::TeamMessage message(int player, std::uint16_t sequence) {
  spl::TeamMessage m;
  m.team = 5;
  m.player = static_cast<std::uint8_t>(player);
  m.sequence = sequence;
  m.ball_seen = true;
  m.ball_age_s = 0.5;
  return m;
}

TEST(TeammateTable, KeepsTheNewestMessageAndDropsStaleOnesAcrossTheWrap) {
  TeammateTable table(10.0);
  EXPECT_TRUE(table.receive(message(2, 65534), 0.0));
  EXPECT_FALSE(table.receive(message(2, 65534), 0.1));  // a duplicate
  EXPECT_FALSE(table.receive(message(2, 65000), 0.2));  // older
  EXPECT_TRUE(table.receive(message(2, 1), 0.3));       // newer after the wrap
  EXPECT_EQ(table.held(2)->sequence, 1);
  EXPECT_TRUE(table.receive(message(2, 0), 20.0));  // silent for 10 s: a restarted sender
  EXPECT_FALSE(table.receive(message(0, 3), 20.0));
  EXPECT_FALSE(table.receive(message(6, 3), 20.0));
}

TEST(TeammateTable, AgesTheHeardStatesAndTheGameControllerDecidesPenalties) {
  TeammateTable table;
  auto m = message(3, 7);
  m.penalised = false;
  table.receive(m, 1.0);
  table.receive(message(1, 1), 2.0);
  std::array<bool, 6> penalised{};
  penalised[3] = true;
  const auto team = table.team(2.5, penalised, true);
  ASSERT_EQ(team.size(), 2u);
  EXPECT_EQ(team[0].player, 1);
  EXPECT_EQ(team[1].player, 3);
  EXPECT_DOUBLE_EQ(team[1].heard_age_s, 1.5);
  EXPECT_DOUBLE_EQ(team[1].ball_age_s, 2.0);
  EXPECT_TRUE(team[1].penalised);
  EXPECT_FALSE(table.team(2.5, penalised, false)[1].penalised);  // no GameController: as heard
  EXPECT_EQ(table.heard_within(2.5, 1.0), 1);
}

}  // namespace
}  // namespace naoloop::team_coordination
