// The Leader as a claim (HULKs' striker claim, B-Human's stability bonus): one robot holds the
// Leader claim (holder, sequence, its time to the ball); every message carries the claim its sender
// knows, so a claim one robot missed reaches it relayed by any other.
//
// Order of claims: a claim with a newer sequence (uint16, wrapping) supersedes an older one; two
// claims with the same sequence (made at once by two robots) are ordered by the lower holder.
// Taking the claim: a field player in play takes it (sequence + 1) when no claim is valid (its
// holder is not a field player in play, per the GameController) and it has the lowest time to the
// Leader's place of the field players it knows (ties: the lower player) — or, since the rivals'
// times are as old as their last messages, once no claim has been valid for wait_per_rank_s times
// the number of rivals it believes faster (so the team is never left without a claimant) — or when its time
// plus the holder's bonus is below the holder's time (the holder's last told figure, less the time since it
// was told: the holder is walking towards the ball). The holder keeps the claim until a claim
// supersedes it.
#pragma once

#include <cstdint>
#include <vector>

#include "team/claims/claims_message.h"

namespace naoloop::claims {

// a supersedes b: a holds a claim and (b none, or a's sequence newer, or equal and a's holder lower).
bool supersedes(const LeaderClaim& a, const LeaderClaim& b);

struct RivalTime {  // a field player's time to the Leader's place, as it last told it
  int player = 0;
  double time_to_ball_s = kTimeToBallMax_s;
};

struct ClaimDecision {
  bool take = false;  // this robot takes the claim now (sequence + 1)
};

// Whether `self` (a field player in play, time own_time_s) takes the claim from `current`.
// current_valid: its holder is a field player in play. bonus_s: the holder's bonus. rivals: the
// other field players in play with their last told times. invalid_for_s: how long no claim has been
// valid for this robot.
struct ClaimWait {
  double invalid_for_s = 0.0;
  double wait_per_rank_s = 0.5;
};
ClaimDecision decide_claim(const LeaderClaim& current, bool current_valid, int self, double own_time_s,
                           double bonus_s, const std::vector<RivalTime>& rivals, const ClaimWait& wait = {});

// The claim `self` makes after `current` (the next sequence).
LeaderClaim next_claim(const LeaderClaim& current, int self, double own_time_s);

}  // namespace naoloop::claims
