// The team message: size, quantised round trip, hostile packets refused by reason.
#include "team/spl/team_message.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace naoloop::spl {
namespace {

TeamMessage sample() {
  TeamMessage m;
  m.team = 12;
  m.player = 4;
  m.sequence = 65535;
  m.fallen = false;
  m.penalised = true;
  m.ball_seen = true;
  m.intention = 5;
  m.x_m = -3.2104;
  m.y_m = 1.5;
  m.theta_rad = -2.9;
  m.pose_std_m = 0.234;
  m.ball_x_m = 0.75;
  m.ball_y_m = -2.9996;
  m.ball_age_s = 1.26;
  m.assignment_hash = 0xdeadbeef;
  m.decision_cycle = 513;
  return m;
}

TEST(TeamMessage, FitsTheLeaguesLimitAndRoundTripsWithinItsQuantisation) {
  const auto bytes = encode_team_message(sample());
  EXPECT_EQ(bytes.size(), kTeamMessageSize);
  EXPECT_LE(bytes.size(), kTeamMessageMaxBytes);
  const auto p = decode_team_message(bytes, 12, 5);
  ASSERT_TRUE(p.ok) << drop_reason_name(p.reason) << " " << p.field;
  const auto& m = p.value;
  EXPECT_EQ(m.player, 4);
  EXPECT_EQ(m.sequence, 65535);
  EXPECT_FALSE(m.fallen);
  EXPECT_TRUE(m.penalised);
  EXPECT_TRUE(m.ball_seen);
  EXPECT_EQ(m.intention, 5);
  EXPECT_NEAR(m.x_m, -3.2104, 0.0005);
  EXPECT_NEAR(m.y_m, 1.5, 0.0005);
  EXPECT_NEAR(m.theta_rad, -2.9, 0.00005);
  EXPECT_NEAR(m.pose_std_m, 0.234, 0.005);
  EXPECT_NEAR(m.ball_x_m, 0.75, 0.0005);
  EXPECT_NEAR(m.ball_y_m, -2.9996, 0.0005);
  EXPECT_NEAR(m.ball_age_s, 1.26, 0.05);
  EXPECT_EQ(m.assignment_hash, 0xdeadbeefu);
  EXPECT_EQ(m.decision_cycle, 513);
}

TEST(TeamMessage, EncodingSaturatesOutOfRangeAndNotFiniteValues) {
  auto m = sample();
  m.x_m = 50.0;
  m.y_m = -std::numeric_limits<double>::infinity();
  m.theta_rad = std::numeric_limits<double>::quiet_NaN();
  m.pose_std_m = 9.0;
  m.ball_age_s = 400.0;
  const auto p = decode_team_message(encode_team_message(m), 12, 5);
  ASSERT_TRUE(p.ok) << p.field;
  EXPECT_DOUBLE_EQ(p.value.x_m, 7.0);
  EXPECT_DOUBLE_EQ(p.value.y_m, 0.0);
  EXPECT_DOUBLE_EQ(p.value.theta_rad, 0.0);
  EXPECT_DOUBLE_EQ(p.value.pose_std_m, 2.55);
  EXPECT_EQ(p.value.ball_age_s, kBallAgeNever_s);
  m = sample();
  m.ball_seen = false;
  const auto unseen = decode_team_message(encode_team_message(m), 12, 5);
  ASSERT_TRUE(unseen.ok);
  EXPECT_FALSE(unseen.value.ball_seen);
  EXPECT_EQ(unseen.value.ball_x_m, 0.0);
  EXPECT_EQ(unseen.value.ball_age_s, kBallAgeNever_s);
  m.theta_rad = 3 * 3.14159265358979;  // wraps to about pi
  EXPECT_NEAR(std::abs(decode_team_message(encode_team_message(m), 12, 5).value.theta_rad), 3.1416, 1e-3);
}

std::vector<std::uint8_t> with_byte(std::size_t index, std::uint8_t value) {
  auto bytes = encode_team_message(sample());
  bytes[index] = value;
  return bytes;
}

std::vector<std::uint8_t> with_i16(std::size_t index, int value) {
  auto bytes = encode_team_message(sample());
  bytes[index] = static_cast<std::uint8_t>(value & 0xff);
  bytes[index + 1] = static_cast<std::uint8_t>((value >> 8) & 0xff);
  return bytes;
}

TEST(TeamMessage, HostileMessagesAreRefusedByReasonAndField) {
  const auto good = encode_team_message(sample());
  for (std::size_t n = 0; n < good.size(); ++n) {
    const auto reason = decode_team_message(good.data(), n, 12, 5).reason;
    EXPECT_EQ(reason, DropReason::kTruncated) << n;
  }
  auto longer = good;
  longer.push_back(0);
  EXPECT_EQ(decode_team_message(longer, 12, 5).reason, DropReason::kWrongSize);
  EXPECT_EQ(decode_team_message(std::vector<std::uint8_t>(129, 'N'), 12, 5).reason, DropReason::kWrongSize);
  EXPECT_EQ(decode_team_message(with_byte(0, 'X'), 12, 5).reason, DropReason::kBadHeader);
  EXPECT_EQ(decode_team_message(with_byte(2, 0), 12, 5).reason, DropReason::kOldVersion);
  EXPECT_EQ(decode_team_message(with_byte(2, 2), 12, 5).reason, DropReason::kNewerVersion);
  EXPECT_EQ(decode_team_message(good, 13, 5).reason, DropReason::kForeignTeam);
  EXPECT_EQ(decode_team_message(with_byte(3, 0), 0, 5).reason, DropReason::kForeignTeam);
  EXPECT_EQ(decode_team_message(with_byte(4, 0), 12, 5).reason, DropReason::kBadPlayer);
  EXPECT_EQ(decode_team_message(with_byte(4, 6), 12, 5).reason, DropReason::kBadPlayer);
  const struct {
    std::vector<std::uint8_t> bytes;
    const char* field;
  } cases[] = {{with_byte(7, 8), "flags"},       {with_byte(8, 9), "intention"},
               {with_i16(9, 7001), "x"},         {with_i16(9, -7001), "x"},
               {with_i16(11, 5001), "y"},        {with_i16(13, 31417), "theta"},
               {with_i16(16, -32768), "ball_x"}, {with_i16(18, 6000), "ball_y"}};
  for (const auto& c : cases) {
    const auto p = decode_team_message(c.bytes, 12, 5);
    ASSERT_FALSE(p.ok) << c.field;
    EXPECT_EQ(p.reason, DropReason::kFieldRange) << c.field;
    EXPECT_EQ(p.field, c.field);
  }
  // Not seen, yet a ball position: inconsistent.
  auto unseen = with_byte(7, 0);
  EXPECT_EQ(decode_team_message(unseen, 12, 5).field, "ball");
}

TEST(TeamMessage, RandomBytesAndRandomMutationsNeverYieldAnOutOfRangeValue) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int i = 0; i < 50000; ++i) {
    std::vector<std::uint8_t> bytes = encode_team_message(sample());
    if (i % 2 == 0) {
      bytes.resize(static_cast<std::size_t>(byte(rng) % 140));
      for (auto& b : bytes) b = static_cast<std::uint8_t>(byte(rng));
    } else {
      for (std::size_t k = 3; k < bytes.size(); ++k) {
        if (byte(rng) < 16) bytes[k] = static_cast<std::uint8_t>(byte(rng));
      }
    }
    const auto p = decode_team_message(bytes, 12, 5);
    if (!p.ok) continue;
    EXPECT_EQ(p.value.team, 12);
    EXPECT_GE(p.value.player, 1);
    EXPECT_LE(p.value.player, 5);
    EXPECT_LE(std::abs(p.value.x_m), kFieldHalfLengthLimit_m);
    EXPECT_LE(std::abs(p.value.y_m), kFieldHalfWidthLimit_m);
    EXPECT_LE(p.value.intention, kIntentionNone);
    EXPECT_TRUE(std::isfinite(p.value.theta_rad));
  }
}

}  // namespace
}  // namespace naoloop::spl
