// The Leader claim: a newer sequence wins (wrapping), equal ones the lower player; the holder's
// bonus holds off a challenger that is only a little faster; without a valid claim the fastest takes it.
#include "team/claims/leader_claim.h"

#include <gtest/gtest.h>

namespace naoloop::claims {
namespace {

LeaderClaim claim(int holder, std::uint16_t sequence, double time_s = 5.0) {
  return {holder, sequence, time_s, 0.0};
}

TEST(LeaderClaim, NewerSequenceSupersedesAcrossTheWrap) {
  EXPECT_TRUE(supersedes(claim(4, 8), claim(2, 7)));
  EXPECT_FALSE(supersedes(claim(2, 7), claim(4, 8)));
  EXPECT_TRUE(supersedes(claim(5, 2), claim(2, 65530)));  // wrapped
  EXPECT_TRUE(supersedes(claim(3, 0), LeaderClaim{}));
  EXPECT_FALSE(supersedes(LeaderClaim{}, claim(3, 0)));
}

TEST(LeaderClaim, EqualSequencesGoToTheLowerPlayer) {
  EXPECT_TRUE(supersedes(claim(2, 9), claim(3, 9)));
  EXPECT_FALSE(supersedes(claim(3, 9), claim(2, 9)));
  EXPECT_FALSE(supersedes(claim(3, 9), claim(3, 9)));
}

TEST(LeaderClaim, TheHoldersBonusHoldsOffASlightlyFasterChallenger) {
  const LeaderClaim holder = claim(2, 4, 6.0);
  EXPECT_FALSE(decide_claim(holder, true, 3, 4.5, 2.0, {}).take);
  EXPECT_TRUE(decide_claim(holder, true, 3, 3.9, 2.0, {}).take);
  LeaderClaim aged = holder;
  aged.info_age_s = 2.0;  // the holder walked for 2 s since it told its time
  EXPECT_FALSE(decide_claim(aged, true, 3, 2.1, 2.0, {}).take);
  EXPECT_TRUE(decide_claim(aged, true, 3, 2.1, 0.0, {}).take);
}

TEST(LeaderClaim, WithoutAValidClaimTheFastestTakesItTiesToTheLowerPlayer) {
  const LeaderClaim stale = claim(5, 10, 1.0);  // e.g. its holder was penalised
  const std::vector<RivalTime> rivals{{2, 4.0}, {3, 3.0}, {4, 3.0}};
  EXPECT_TRUE(decide_claim(stale, false, 3, 3.0, 2.0, rivals).take);
  EXPECT_FALSE(decide_claim(stale, false, 4, 3.0, 2.0, rivals).take);
  EXPECT_FALSE(decide_claim(stale, false, 2, 4.0, 2.0, rivals).take);
  // Those believed slower step in after waiting their rank's turn (the rivals' times may be old).
  EXPECT_FALSE(decide_claim(stale, false, 2, 4.0, 2.0, rivals, {0.9, 0.5}).take);  // two faster: 1 s
  EXPECT_TRUE(decide_claim(stale, false, 2, 4.0, 2.0, rivals, {1.0, 0.5}).take);
  EXPECT_TRUE(decide_claim(stale, false, 4, 3.0, 2.0, rivals, {0.5, 0.5}).take);
  const LeaderClaim next = next_claim(stale, 3, 3.0);
  EXPECT_EQ(next.holder, 3);
  EXPECT_EQ(next.sequence, 11);
  EXPECT_TRUE(supersedes(next, stale));
}

}  // namespace
}  // namespace naoloop::claims
