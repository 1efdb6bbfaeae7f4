// Return data v4: layout, round trip, hostile packets.
#include "team/spl/return_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace naoloop::spl {
namespace {

ReturnData sample() {
  ReturnData r;
  r.player = 3;
  r.team = 12;
  r.fallen = true;
  r.pose_x_mm = -1500.5f;
  r.pose_y_mm = 200.0f;
  r.pose_theta_rad = 1.25f;
  r.ball_age_s = 0.5f;
  r.ball_x_mm = 300.0f;
  r.ball_y_mm = -40.0f;
  return r;
}

TEST(ReturnData, SerialisesTo32BytesAndRoundTrips) {
  const auto bytes = serialise_return_data(sample());
  ASSERT_EQ(bytes.size(), kReturnDataSize);
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 4), "RGrt");
  EXPECT_EQ(bytes[4], 4);
  EXPECT_EQ(bytes[5], 3);
  EXPECT_EQ(bytes[6], 12);
  EXPECT_EQ(bytes[7], 1);
  float x = 0;
  const std::uint32_t bits =
      bytes[8] | (bytes[9] << 8) | (bytes[10] << 16) | (static_cast<std::uint32_t>(bytes[11]) << 24);
  std::memcpy(&x, &bits, 4);
  EXPECT_EQ(x, -1500.5f);
  const auto p = parse_return_data(bytes, 12);
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(p.value.player, 3);
  EXPECT_TRUE(p.value.fallen);
  EXPECT_EQ(p.value.pose_theta_rad, 1.25f);
  EXPECT_EQ(p.value.ball_y_mm, -40.0f);
}

TEST(ReturnData, HostilePacketsAreRefusedByReason) {
  const auto good = serialise_return_data(sample());
  for (std::size_t n = 0; n < good.size(); ++n)
    EXPECT_EQ(parse_return_data(good.data(), n, 12).reason, DropReason::kTruncated) << n;
  auto bad = good;
  bad[1] = 'X';
  EXPECT_EQ(parse_return_data(bad, 12).reason, DropReason::kBadHeader);
  bad = good;
  bad[4] = 3;
  EXPECT_EQ(parse_return_data(bad, 12).reason, DropReason::kOldVersion);
  bad = good;
  bad[5] = 0;
  EXPECT_EQ(parse_return_data(bad, 12).reason, DropReason::kBadPlayer);
  bad = good;
  bad[7] = 2;
  EXPECT_EQ(parse_return_data(bad, 12).reason, DropReason::kFieldRange);
  EXPECT_EQ(parse_return_data(good, 13).reason, DropReason::kForeignTeam);
  auto nan = sample();
  nan.pose_y_mm = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(parse_return_data(serialise_return_data(nan), 12).reason, DropReason::kNotFinite);
  auto inf = sample();
  inf.ball_age_s = std::numeric_limits<float>::infinity();
  EXPECT_EQ(parse_return_data(serialise_return_data(inf), 12).reason, DropReason::kNotFinite);
  auto longer = good;
  longer.push_back(0);
  EXPECT_EQ(parse_return_data(longer, 12).reason, DropReason::kWrongSize);
}

}  // namespace
}  // namespace naoloop::spl
