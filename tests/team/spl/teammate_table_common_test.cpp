// spl::TeammateTable: stale sequence numbers dropped, a restarted sender accepted, the ball age
// left as told (the snapshot adds the heard age once), the GameController's penalties on top.
#include <gtest/gtest.h>

#include "team/spl/teammate_table.h"

namespace naoloop::spl {
namespace {

TeamMessage from(int player, std::uint16_t sequence) {
  TeamMessage m;
  m.player = static_cast<std::uint8_t>(player);
  m.sequence = sequence;
  m.ball_seen = true;
  m.ball_age_s = 0.5;
  m.intention = 2;
  return m;
}

TEST(SplTeammateTable, DropsStaleSequencesAndKeepsTheBallAgeAsTold) {
  TeammateTable table(10.0);
  EXPECT_TRUE(table.receive(from(3, 65535), 0.0));
  EXPECT_TRUE(table.receive(from(3, 0), 1.0));  // wrapped: newer
  EXPECT_FALSE(table.receive(from(3, 65000), 2.0));
  EXPECT_TRUE(table.receive(from(3, 7), 20.0));  // silent for 19 s: a restart
  EXPECT_FALSE(table.receive(from(9, 1), 20.0));
  std::array<bool, 6> penalised{};
  penalised[3] = true;
  const auto team = table.team(22.0, penalised, true);
  ASSERT_EQ(team.size(), 1u);
  EXPECT_DOUBLE_EQ(team[0].heard_age_s, 2.0);
  EXPECT_DOUBLE_EQ(team[0].ball_age_s, 0.5);
  EXPECT_TRUE(team[0].penalised);
  EXPECT_EQ(team[0].intention, team::Role::kLeader);
  EXPECT_FALSE(table.team(22.0, penalised, false)[0].penalised);
}

}  // namespace
}  // namespace naoloop::spl
