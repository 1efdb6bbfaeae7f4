// The team's own SPL team message: what one robot tells its teammates, in 27 bytes (the league
// allows 128 of the team's own payload per message, UDP broadcast on port 10000 + team number).
//
// Wire layout, little-endian, packed, kTeamMessageSize bytes:
//   off size field            encoding                                  range accepted
//   0   2    magic "NL"
//   2   1    version          kTeamMessageVersion (1)
//   3   1    team             team number                                1..255, ours
//   4   1    player           player number                              1..max_player
//   5   2    sequence         uint16, +1 per message of this sender (wraps)
//   7   1    flags            bit 0 fallen, bit 1 penalised, bit 2 ball seen; others 0
//   8   1    intention        role index (common/team/core Role order, 8 = none)  0..8
//   9   2    x                int16 mm, field frame                      |x| <= 7000
//   11  2    y                int16 mm                                    |y| <= 5000
//   13  2    theta            int16 in 1e-4 rad                          |theta| <= 31416
//   15  1    pose_std         uint8 cm (255: 2.55 m or more)
//   16  2    ball x           int16 mm, field frame (0 if not seen)      |x| <= 7000
//   18  2    ball y           int16 mm                                    |y| <= 5000
//   20  1    ball age         uint8 in 0.1 s (255: 25.5 s or more, or never seen)
//   21  4    assignment hash  uint32: the sender's current decision (common/team/core Assignment::hash)
//   25  2    decision cycle   uint16: the team cycle of that decision (wraps)
// Field frame: origin at the centre circle, x towards the opponent goal, y left, metres in the
// decoded struct. Encoding saturates at the range limits; decoding refuses values outside them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "team/spl/drop_reason.h"

namespace naoloop::spl {

inline constexpr std::size_t kTeamMessageSize = 27;
inline constexpr std::size_t kTeamMessageMaxBytes = 128;  // the league's limit
inline constexpr std::uint8_t kTeamMessageVersion = 1;
inline constexpr int kTeamPortBase = 10000;  // team port = 10000 + team number
inline constexpr std::uint8_t kIntentionNone = 8;
inline constexpr double kFieldHalfLengthLimit_m = 7.0;  // accepted |x| (field 9 m + border)
inline constexpr double kFieldHalfWidthLimit_m = 5.0;   // accepted |y| (field 6 m + border)
inline constexpr double kBallAgeNever_s = 1e9;          // decoded age of "not seen recently"
inline constexpr double kBallAgeMax_s = 25.4;           // largest age encoded exactly

struct TeamMessage {
  std::uint8_t team = 1;
  std::uint8_t player = 1;
  std::uint16_t sequence = 0;
  bool fallen = false;
  bool penalised = false;
  bool ball_seen = false;
  std::uint8_t intention = kIntentionNone;
  double x_m = 0.0, y_m = 0.0, theta_rad = 0.0;
  double pose_std_m = 0.0;
  double ball_x_m = 0.0, ball_y_m = 0.0;
  double ball_age_s = kBallAgeNever_s;
  std::uint32_t assignment_hash = 0;
  std::uint16_t decision_cycle = 0;
};

// Encodes `message` (numbers quantised and saturated as in the table; NaN becomes 0 and the
// message is still sent, so a robot's own bad estimate never silences it).
std::vector<std::uint8_t> encode_team_message(const TeamMessage& message);

// Validates and decodes one datagram of team `our_team` with players 1..max_player.
Parsed<TeamMessage> decode_team_message(const std::uint8_t* data, std::size_t size, int our_team,
                                        int max_player);
inline Parsed<TeamMessage> decode_team_message(const std::vector<std::uint8_t>& bytes, int our_team,
                                               int max_player) {
  return decode_team_message(bytes.data(), bytes.size(), our_team, max_player);
}

// The port a team broadcasts on.
inline int team_port(int team_number) { return kTeamPortBase + team_number; }

}  // namespace naoloop::spl
