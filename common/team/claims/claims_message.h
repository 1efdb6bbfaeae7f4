// The claims protocol's team message: what one robot tells its teammates, in 42 bytes (the league
// allows 128 of the team's own payload, UDP broadcast on port 10000 + team number).
//
// Besides its own state, every message carries the sender's view of the two things the team must
// agree on, so a message one robot missed reaches it relayed by any other: the Leader claim
// (holder, claim sequence, the holder's time to the ball and how old that figure is) and the posts
// of the newest epoch it knows (epoch, authority, situation, the Leader the posts were made for,
// one post per player). A claim or an epoch can be scheduled: it takes effect `activates in` after
// the message arrives (a relay carries what is left of the delay), so the robots that heard it —
// first-hand or relayed — switch together.
//
// Wire layout, little-endian, packed, kClaimsMessageSize bytes:
//   off size field              encoding                                     range accepted
//   0   2    magic "NC"
//   2   1    version            kClaimsMessageVersion (1)
//   3   1    team               team number                                   1..255, ours
//   4   1    player             sender's player number                        1..max_player
//   5   2    sequence           uint16, +1 per message of this sender (wraps)
//   7   1    flags              bit 0 fallen, bit 1 ball seen; others 0
//   8   2    x                  int16 mm, field frame                         |x| <= 7000
//   10  2    y                  int16 mm                                      |y| <= 5000
//   12  2    theta              int16 in 1e-4 rad                             |theta| <= 31416
//   14  1    pose_std           uint8 cm (255: 2.55 m or more)
//   15  1    own role           the role the sender claims for itself         0..8 (Role order)
//   16  2    ball x             int16 mm (0 if not seen)                      |x| <= 7000
//   18  2    ball y             int16 mm (0 if not seen)                      |y| <= 5000
//   20  1    ball age           uint8 in 0.1 s (255: 25.5 s or more / never)
//   21  2    own time to ball   uint16 in 0.01 s (65535: 655 s or more)
//   23  1    leader holder      player holding the Leader claim (0: none)     0..max_player
//   24  2    leader sequence    uint16 claim sequence (wraps; newer wins)
//   26  2    leader time        uint16 in 0.01 s: the holder's time to ball
//   28  1    leader info age    uint8 in 0.1 s: age of that time when sent (255: 25.5 s or more)
//   29  1    leader activates   uint8 in 0.1 s: the claim takes effect this long after arrival
//   30  2    epoch              uint16 posts epoch (wraps; newer wins)
//   32  1    authority          player that made the epoch (0: no epoch yet)  0..max_player
//   33  1    situation          bits 0-1 Situation, bit 2 Leader2 in the list; others 0
//   34  1    epoch leader       the Leader the posts were made for (0: none)  0..max_player
//   35  5    posts              players 1..5: task index + 1 in the epoch's task list (0: none)  0..5
//   40  1    epoch activates    uint8 in 0.1 s: the epoch takes effect this long after arrival
//   41  1    keeper             the goalkeeper as the sender's GameController says (0: none)
// Field frame of common/team/core/team_state.h. Encoding saturates at the range limits; decoding
// refuses values outside them.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "team/spl/drop_reason.h"

namespace naoloop::claims {

inline constexpr std::size_t kClaimsMessageSize = 42;
inline constexpr std::uint8_t kClaimsMessageVersion = 1;
inline constexpr int kMaxMessagePlayers = 5;       // posts are carried for players 1..5
inline constexpr double kTimeToBallMax_s = 655.0;  // encoded times saturate here
inline constexpr double kInfoAgeMax_s = 25.5;
inline constexpr double kBallAgeNever_s = 1e9;

struct LeaderClaim {
  int holder = 0;              // 0: no claim
  std::uint16_t sequence = 0;  // newer (wrapping) wins; equal: the lower holder
  double time_to_ball_s = kTimeToBallMax_s;
  double info_age_s = 0.0;     // how old time_to_ball_s is (at sending / now)
  double activate_in_s = 0.0;  // takes effect this long after arrival (0: now)
};

struct PostsEpoch {
  std::uint16_t epoch = 0;
  int authority = 0;  // 0: no epoch yet
  int situation = 0;  // team::Situation as int
  bool leader2 = false;
  int leader = 0;                                   // the Leader these posts were made for
  std::array<int, 6> post{-1, -1, -1, -1, -1, -1};  // [player]: task index, -1 none ([0] unused)
  double activate_in_s = 0.0;                       // takes effect this long after arrival (0: now)
};

struct ClaimsMessage {
  std::uint8_t team = 1;
  std::uint8_t player = 1;
  std::uint16_t sequence = 0;
  bool fallen = false;
  bool ball_seen = false;
  double x_m = 0.0, y_m = 0.0, theta_rad = 0.0;
  double pose_std_m = 0.0;
  double ball_x_m = 0.0, ball_y_m = 0.0;
  double ball_age_s = kBallAgeNever_s;
  std::uint8_t own_role = 8;  // team::Role index, 8 = kNone
  double own_time_to_ball_s = kTimeToBallMax_s;
  LeaderClaim leader;
  PostsEpoch posts;
  int keeper = 0;
};

// Encodes `message` (quantised and saturated as in the table; NaN becomes 0 or the maximum).
std::vector<std::uint8_t> encode_claims_message(const ClaimsMessage& message);

// Validates and decodes one datagram of team `our_team` with players 1..max_player (<= 5).
spl::Parsed<ClaimsMessage> decode_claims_message(const std::uint8_t* data, std::size_t size, int our_team,
                                                 int max_player);
inline spl::Parsed<ClaimsMessage> decode_claims_message(const std::vector<std::uint8_t>& bytes, int our_team,
                                                        int max_player) {
  return decode_claims_message(bytes.data(), bytes.size(), our_team, max_player);
}

}  // namespace naoloop::claims
