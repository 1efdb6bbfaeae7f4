// The claims message: 42 bytes, a quantised round trip, hostile packets refused by reason.
#include "team/claims/claims_message.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace naoloop::claims {
namespace {

using spl::DropReason;

ClaimsMessage sample() {
  ClaimsMessage m;
  m.team = 12;
  m.player = 4;
  m.sequence = 65535;
  m.fallen = true;
  m.ball_seen = true;
  m.x_m = -3.2104;
  m.y_m = 1.5;
  m.theta_rad = -2.9;
  m.pose_std_m = 0.234;
  m.own_role = 2;
  m.ball_x_m = 0.75;
  m.ball_y_m = -2.9996;
  m.ball_age_s = 1.26;
  m.own_time_to_ball_s = 12.345;
  m.leader = {3, 40000, 7.5, 1.2, 0.8};
  m.posts.epoch = 65534;
  m.posts.authority = 1;
  m.posts.situation = 3;
  m.posts.leader2 = true;
  m.posts.leader = 3;
  m.posts.post = {-1, -1, 2, 0, 4, 1};
  m.posts.activate_in_s = 1.5;
  m.keeper = 1;
  return m;
}

TEST(ClaimsMessage, FitsTheLeaguesLimitAndRoundTripsWithinItsQuantisation) {
  const auto bytes = encode_claims_message(sample());
  EXPECT_EQ(bytes.size(), kClaimsMessageSize);
  EXPECT_LE(bytes.size(), 128u);
  const auto p = decode_claims_message(bytes, 12, 5);
  ASSERT_TRUE(p.ok) << spl::drop_reason_name(p.reason) << " " << p.field;
  const ClaimsMessage& m = p.value;
  EXPECT_EQ(m.player, 4);
  EXPECT_EQ(m.sequence, 65535);
  EXPECT_TRUE(m.fallen);
  EXPECT_TRUE(m.ball_seen);
  EXPECT_NEAR(m.x_m, -3.2104, 0.0005);
  EXPECT_NEAR(m.y_m, 1.5, 0.0005);
  EXPECT_NEAR(m.theta_rad, -2.9, 0.00005);
  EXPECT_NEAR(m.pose_std_m, 0.234, 0.005);
  EXPECT_EQ(m.own_role, 2);
  EXPECT_NEAR(m.ball_x_m, 0.75, 0.0005);
  EXPECT_NEAR(m.ball_y_m, -2.9996, 0.0005);
  EXPECT_NEAR(m.ball_age_s, 1.26, 0.05);
  EXPECT_NEAR(m.own_time_to_ball_s, 12.345, 0.005);
  EXPECT_EQ(m.leader.holder, 3);
  EXPECT_EQ(m.leader.sequence, 40000);
  EXPECT_NEAR(m.leader.time_to_ball_s, 7.5, 0.005);
  EXPECT_NEAR(m.leader.info_age_s, 1.2, 0.05);
  EXPECT_NEAR(m.leader.activate_in_s, 0.8, 0.05);
  EXPECT_NEAR(m.posts.activate_in_s, 1.5, 0.05);
  EXPECT_EQ(m.posts.epoch, 65534);
  EXPECT_EQ(m.posts.authority, 1);
  EXPECT_EQ(m.posts.situation, 3);
  EXPECT_TRUE(m.posts.leader2);
  EXPECT_EQ(m.posts.leader, 3);
  for (int p = 1; p <= 5; ++p)
    EXPECT_EQ(m.posts.post[static_cast<std::size_t>(p)], sample().posts.post[static_cast<std::size_t>(p)])
        << p;
  EXPECT_EQ(m.keeper, 1);
}

TEST(ClaimsMessage, EncodingSaturatesOutOfRangeAndNotFiniteValues) {
  ClaimsMessage m = sample();
  m.x_m = 50.0;
  m.y_m = -std::numeric_limits<double>::infinity();
  m.own_time_to_ball_s = std::numeric_limits<double>::quiet_NaN();
  m.leader.time_to_ball_s = 1e6;
  m.leader.info_age_s = 100.0;
  m.ball_age_s = 99.0;
  const auto p = decode_claims_message(encode_claims_message(m), 12, 5);
  ASSERT_TRUE(p.ok) << p.field;
  EXPECT_DOUBLE_EQ(p.value.x_m, 7.0);
  EXPECT_DOUBLE_EQ(p.value.y_m, 0.0);
  EXPECT_DOUBLE_EQ(p.value.own_time_to_ball_s, 655.35);
  EXPECT_DOUBLE_EQ(p.value.leader.time_to_ball_s, 655.35);
  EXPECT_DOUBLE_EQ(p.value.leader.info_age_s, 25.5);
  EXPECT_DOUBLE_EQ(p.value.ball_age_s, kBallAgeNever_s);
}

TEST(ClaimsMessage, RefusesEachMalformedFieldByReason) {
  const auto good = encode_claims_message(sample());
  struct Case {
    std::size_t offset;
    std::uint8_t value;
    DropReason reason;
  };
  const Case cases[] = {
      {0, 'X', DropReason::kBadHeader},  {2, 0, DropReason::kOldVersion},
      {2, 2, DropReason::kNewerVersion}, {3, 13, DropReason::kForeignTeam},
      {4, 0, DropReason::kBadPlayer},    {4, 6, DropReason::kBadPlayer},
      {7, 4, DropReason::kFieldRange},   {9, 0x7f, DropReason::kFieldRange},
      {15, 9, DropReason::kFieldRange},  {23, 6, DropReason::kFieldRange},
      {32, 9, DropReason::kFieldRange},  {33, 8, DropReason::kFieldRange},
      {34, 7, DropReason::kFieldRange},  {37, 6, DropReason::kFieldRange},
      {41, 6, DropReason::kFieldRange},
  };
  for (const Case& c : cases) {
    auto bytes = good;
    bytes[c.offset] = c.value;
    const auto p = decode_claims_message(bytes, 12, 5);
    EXPECT_FALSE(p.ok) << "offset " << c.offset;
    EXPECT_EQ(p.reason, c.reason) << "offset " << c.offset << ": " << spl::drop_reason_name(p.reason);
  }
}

TEST(ClaimsMessage, RefusesShortLongAndUnseenBallWithCoordinates) {
  auto bytes = encode_claims_message(sample());
  for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{2}, std::size_t{41}}) {
    const auto p = decode_claims_message(bytes.data(), n, 12, 5);
    EXPECT_EQ(p.reason, DropReason::kTruncated) << n;
  }
  auto longer = bytes;
  longer.push_back(0);
  EXPECT_EQ(decode_claims_message(longer, 12, 5).reason, DropReason::kWrongSize);
  longer.resize(129, 0);
  EXPECT_EQ(decode_claims_message(longer, 12, 5).reason, DropReason::kWrongSize);
  bytes[7] = 0;  // ball not seen, its coordinates still set
  const auto p = decode_claims_message(bytes, 12, 5);
  EXPECT_EQ(p.reason, DropReason::kFieldRange);
  EXPECT_EQ(p.field, "ball");
}

TEST(ClaimsMessage, RandomBytesNeverCrashAndAreMostlyRefused) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  int accepted = 0;
  for (int i = 0; i < 5000; ++i) {
    auto bytes = encode_claims_message(sample());
    for (int k = 0; k < 3; ++k)
      bytes[static_cast<std::size_t>(byte(rng)) % bytes.size()] = static_cast<std::uint8_t>(byte(rng));
    const auto p = decode_claims_message(bytes, 12, 5);
    if (!p.ok) continue;
    ++accepted;
    // Whatever is accepted re-encodes within the documented ranges.
    EXPECT_TRUE(decode_claims_message(encode_claims_message(p.value), 12, 5).ok);
  }
  EXPECT_GT(accepted, 0);
  EXPECT_LT(accepted, 5000);
}

}  // namespace
}  // namespace naoloop::claims
