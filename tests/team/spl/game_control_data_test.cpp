// GameController data v18: round trip, the exact layout, and hostile packets refused by reason.
#include "team/spl/game_control_data.h"

#include <gtest/gtest.h>

#include <random>

namespace naoloop::spl {
namespace {

GameControlData sample_game() {
  GameControlData d;
  d.packet_number = 42;
  d.players_per_team = 5;
  d.state = GcState::kPlaying;
  d.set_play = GcSetPlay::kKickIn;
  d.first_half = false;
  d.kicking_team = 12;
  d.secs_remaining = -3;
  d.secondary_time = 17;
  d.teams[0].team_number = 12;
  d.teams[0].message_budget = 1187;
  d.teams[0].field_player_colour = 2;
  d.teams[0].players[2].penalty = 5;
  d.teams[0].players[2].secs_till_unpenalised = 29;
  d.teams[1].team_number = 33;
  d.teams[1].score = 3;
  d.teams[1].single_shots = 0x0102;
  return d;
}

TEST(GameControlData, SerialisesTo118BytesInTheLeaguesLayout) {
  const auto bytes = serialise_game_control(sample_game());
  ASSERT_EQ(bytes.size(), kGameControlSize);
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 4), "RGme");
  EXPECT_EQ(bytes[4], 18);
  EXPECT_EQ(bytes[5], 42);
  EXPECT_EQ(bytes[10], 3);     // state
  EXPECT_EQ(bytes[11], 4);     // setPlay
  EXPECT_EQ(bytes[13], 12);    // kickingTeam
  EXPECT_EQ(bytes[14], 0xfd);  // secsRemaining -3, little-endian
  EXPECT_EQ(bytes[15], 0xff);
  EXPECT_EQ(bytes[18], 12);               // teams[0].teamNumber
  EXPECT_EQ(bytes[18 + 8], 1187 & 0xff);  // messageBudget low byte
  EXPECT_EQ(bytes[18 + 9], 1187 >> 8);
  EXPECT_EQ(bytes[18 + 10 + 2 * 2], 5);  // players[2].penalty
  EXPECT_EQ(bytes[18 + 10 + 2 * 2 + 1], 29);
  EXPECT_EQ(bytes[68], 33);        // teams[1].teamNumber
  EXPECT_EQ(bytes[68 + 6], 0x02);  // singleShots low byte
}

TEST(GameControlData, RoundTripKeepsEveryField) {
  const auto original = sample_game();
  const auto parsed = parse_game_control(serialise_game_control(original), 12);
  ASSERT_TRUE(parsed.ok) << drop_reason_name(parsed.reason) << " " << parsed.field;
  const auto& d = parsed.value;
  EXPECT_EQ(d.packet_number, 42);
  EXPECT_EQ(d.state, GcState::kPlaying);
  EXPECT_EQ(d.set_play, GcSetPlay::kKickIn);
  EXPECT_FALSE(d.first_half);
  EXPECT_EQ(d.secs_remaining, -3);
  EXPECT_EQ(d.secondary_time, 17);
  ASSERT_NE(d.team(12), nullptr);
  EXPECT_EQ(d.team(12)->message_budget, 1187);
  EXPECT_EQ(d.team(12)->players[2].penalty, 5);
  EXPECT_EQ(d.team(33)->score, 3);
  EXPECT_EQ(d.team(33)->single_shots, 0x0102);
  EXPECT_EQ(serialise_game_control(d), serialise_game_control(original));
}

Parsed<GameControlData> parse_modified(std::size_t index, std::uint8_t value, int team = 12) {
  auto bytes = serialise_game_control(sample_game());
  bytes[index] = value;
  return parse_game_control(bytes, team);
}

TEST(GameControlData, EveryTruncationIsRefusedAsTruncated) {
  const auto bytes = serialise_game_control(sample_game());
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    const auto p = parse_game_control(bytes.data(), n, 12);
    ASSERT_FALSE(p.ok) << n;
    EXPECT_EQ(p.reason, DropReason::kTruncated) << n;
  }
}

TEST(GameControlData, HostileHeadersVersionsSizesAndTeamsAreRefusedByReason) {
  EXPECT_EQ(parse_modified(0, 'X').reason, DropReason::kBadHeader);
  EXPECT_EQ(parse_modified(3, 't').reason, DropReason::kBadHeader);
  EXPECT_EQ(parse_modified(4, 17).reason, DropReason::kOldVersion);
  EXPECT_EQ(parse_modified(4, 10).reason, DropReason::kOldVersion);  // the report's 2017 version
  EXPECT_EQ(parse_modified(4, 19).reason, DropReason::kNewerVersion);
  auto longer = serialise_game_control(sample_game());
  longer.push_back(0);
  EXPECT_EQ(parse_game_control(longer, 12).reason, DropReason::kWrongSize);
  const auto foreign = parse_game_control(serialise_game_control(sample_game()), 7);
  EXPECT_FALSE(foreign.ok);
  EXPECT_EQ(foreign.reason, DropReason::kForeignTeam);
  EXPECT_TRUE(parse_game_control(serialise_game_control(sample_game()), 0).ok);  // any game
}

TEST(GameControlData, OutOfRangeFieldsAreRefusedNamingTheField) {
  const struct {
    std::size_t index;
    std::uint8_t value;
    const char* field;
  } cases[] = {{6, 0, "playersPerTeam"},  {6, 21, "playersPerTeam"},     {7, 2, "competitionPhase"},
               {8, 4, "competitionType"}, {9, 4, "gamePhase"},           {10, 6, "state"},
               {11, 6, "setPlay"},        {12, 2, "firstHalf"},          {13, 99, "kickingTeam"},
               {68, 12, "teamNumber"},    {19, 10, "fieldPlayerColour"}, {20, 200, "goalkeeperColour"},
               {21, 21, "goalkeeper"},    {28, 11, "penalty"},           {68 + 10 + 38, 13, "penalty"}};
  for (const auto& c : cases) {
    const auto p = parse_modified(c.index, c.value);
    ASSERT_FALSE(p.ok) << c.field;
    EXPECT_EQ(p.reason, DropReason::kFieldRange) << c.field;
    EXPECT_EQ(p.field, c.field);
  }
  EXPECT_TRUE(parse_modified(13, kKickingTeamNone).ok);
  EXPECT_TRUE(parse_modified(28, kPenaltySubstitute).ok);
  EXPECT_TRUE(parse_modified(10, 5).ok);  // standby
}

TEST(GameControlData, RandomBytesNeverParseAndRandomFieldsAreCheckedWithoutCrashing) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<std::size_t> length(0, 300);
  DropCounters counters;
  for (int i = 0; i < 20000; ++i) {
    std::vector<std::uint8_t> bytes(length(rng));
    for (auto& b : bytes) b = static_cast<std::uint8_t>(byte(rng));
    const auto p = parse_game_control(bytes, 12);
    ASSERT_FALSE(p.ok);
    counters.count(p.reason);
  }
  EXPECT_EQ(counters.total(), 20000u);
  EXPECT_EQ(counters.get(DropReason::kBadHeader), 20000u - counters.get(DropReason::kTruncated));
  // Valid header and version, random body: every accepted packet still has valid fields.
  int accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    auto bytes = serialise_game_control(sample_game());
    for (std::size_t k = 5; k < bytes.size(); ++k) {
      if (byte(rng) < 8) bytes[k] = static_cast<std::uint8_t>(byte(rng));
    }
    const auto p = parse_game_control(bytes, 12);
    if (!p.ok) continue;
    ++accepted;
    EXPECT_LE(static_cast<int>(p.value.state), 5);
    EXPECT_LE(static_cast<int>(p.value.set_play), 5);
    EXPECT_NE(p.value.team(12), nullptr);
  }
  EXPECT_GT(accepted, 0);
}

TEST(DropCounters, CountsByReasonAndSummarises) {
  DropCounters c;
  EXPECT_EQ(c.summary(), "none");
  c.count(DropReason::kTruncated);
  c.count(DropReason::kTruncated);
  c.count(DropReason::kForeignTeam);
  EXPECT_EQ(c.total(), 3u);
  EXPECT_EQ(c.summary(), "truncated=2 foreign_team=1");
}

}  // namespace
}  // namespace naoloop::spl
