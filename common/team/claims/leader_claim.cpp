#include "team/claims/leader_claim.h"

#include <algorithm>

namespace naoloop::claims {
namespace {

// Signed distance from b to a in the wrapping uint16 sense.
int sequence_ahead(std::uint16_t a, std::uint16_t b) {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(a - b));
}

}  // namespace

bool supersedes(const LeaderClaim& a, const LeaderClaim& b) {
  if (a.holder == 0) return false;
  if (b.holder == 0) return true;
  const int ahead = sequence_ahead(a.sequence, b.sequence);
  if (ahead != 0) return ahead > 0;
  return a.holder < b.holder;
}

ClaimDecision decide_claim(const LeaderClaim& current, bool current_valid, int self, double own_time_s,
                           double bonus_s, const std::vector<RivalTime>& rivals, const ClaimWait& wait) {
  ClaimDecision d;
  if (current_valid && current.holder == self) return d;  // held already
  if (current_valid) {
    const double holder_now_s = std::max(0.0, current.time_to_ball_s - current.info_age_s);
    d.take = own_time_s + bonus_s < holder_now_s;
    return d;
  }
  int faster = 0;
  for (const RivalTime& r : rivals) {
    if (r.player == self) continue;
    if (r.time_to_ball_s < own_time_s || (r.time_to_ball_s == own_time_s && r.player < self)) ++faster;
  }
  d.take = faster == 0 || wait.invalid_for_s >= faster * wait.wait_per_rank_s - 1e-9;
  return d;
}

LeaderClaim next_claim(const LeaderClaim& current, int self, double own_time_s) {
  LeaderClaim c;
  c.holder = self;
  c.sequence = static_cast<std::uint16_t>(current.sequence + 1);
  c.time_to_ball_s = std::min(own_time_s, kTimeToBallMax_s);
  c.info_age_s = 0.0;
  return c;
}

}  // namespace naoloop::claims
