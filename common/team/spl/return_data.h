// RoboCupGameControlReturnData, version 4: what each robot sends back to the GameController
// (unicast to the sender of the GameController packets, UDP port 3939), about once a second.
//
// Wire layout, little-endian, packed, 32 bytes:
//   0   4   header "RGrt"
//   4   1   version (4)
//   5   1   playerNum   1..20
//   6   1   teamNum     1..255
//   7   1   fallen      0 or 1
//   8   12  pose[3]     float: x mm, y mm, theta rad; field frame (origin at the centre, x towards
//                       the opponent goal, y left)
//   20  4   ballAge     float seconds since the ball was last seen; -1 if never
//   24  8   ball[2]     float: ball x, y in mm relative to the robot (robot frame)
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "team/spl/drop_reason.h"

namespace naoloop::spl {

inline constexpr std::uint16_t kReturnDataPort = 3939;
inline constexpr std::uint8_t kReturnDataVersion = 4;
inline constexpr std::size_t kReturnDataSize = 32;

struct ReturnData {
  std::uint8_t player = 1;
  std::uint8_t team = 1;
  bool fallen = false;
  float pose_x_mm = 0.0f, pose_y_mm = 0.0f, pose_theta_rad = 0.0f;
  float ball_age_s = -1.0f;
  float ball_x_mm = 0.0f, ball_y_mm = 0.0f;
};

// Validates and decodes one datagram; `our_team` 0 accepts any team.
Parsed<ReturnData> parse_return_data(const std::uint8_t* data, std::size_t size, int our_team);
inline Parsed<ReturnData> parse_return_data(const std::vector<std::uint8_t>& bytes, int our_team) {
  return parse_return_data(bytes.data(), bytes.size(), our_team);
}

std::vector<std::uint8_t> serialise_return_data(const ReturnData& data);

}  // namespace naoloop::spl
