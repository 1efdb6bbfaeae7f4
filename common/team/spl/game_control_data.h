// RoboCupGameControlData, struct version 18 (GameController 3, NAO SPL since 2024): what the
// GameController broadcasts on UDP port 3838 twice a second.
//
// Wire layout, little-endian, packed, 118 bytes:
//   offset  size  field
//   0       4     header "RGme"
//   4       1     version (18)
//   5       1     packetNumber (wraps)
//   6       1     playersPerTeam          1..20
//   7       1     competitionPhase        0 round robin, 1 play-off
//   8       1     competitionType         0..3
//   9       1     gamePhase               0 normal, 1 penalty shoot-out, 2 overtime, 3 timeout
//   10      1     state                   0 initial, 1 ready, 2 set, 3 playing, 4 finished, 5 standby
//   11      1     setPlay                 0 none, 1 goal kick, 2 pushing free kick, 3 corner kick,
//                                         4 kick-in, 5 penalty kick
//   12      1     firstHalf               0 or 1
//   13      1     kickingTeam             a team number of this game, or 255 (none)
//   14      2     secsRemaining  int16    seconds left in the half (negative in added time)
//   16      2     secondaryTime  int16    seconds of the current sub-phase (set play, ready, ...)
//   18      50    teams[0]   TeamInfo
//   68      50    teams[1]   TeamInfo
// TeamInfo (50 bytes): teamNumber, fieldPlayerColour 0..9, goalkeeperColour 0..9, goalkeeper
// 0..20 (0: none), score, penaltyShot (uint8 each); singleShots, messageBudget (uint16);
// players[20] of RobotInfo {penalty, secsTillUnpenalised} (uint8 each). Penalty codes: 0 none,
// 1..10 the SPL penalties, 14 substitute, 15 manual.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "team/spl/drop_reason.h"

namespace naoloop::spl {

inline constexpr std::uint16_t kGameControllerPort = 3838;
inline constexpr std::uint8_t kGameControlVersion = 18;
inline constexpr std::size_t kGameControlSize = 118;
inline constexpr int kMaxNumPlayers = 20;
inline constexpr std::uint8_t kKickingTeamNone = 255;

enum class GcState : std::uint8_t {
  kInitial = 0,
  kReady = 1,
  kSet = 2,
  kPlaying = 3,
  kFinished = 4,
  kStandby = 5
};
enum class GcSetPlay : std::uint8_t {
  kNone = 0,
  kGoalKick = 1,
  kPushingFreeKick = 2,
  kCornerKick = 3,
  kKickIn = 4,
  kPenaltyKick = 5
};
inline constexpr std::uint8_t kPenaltyNone = 0;
inline constexpr std::uint8_t kPenaltySubstitute = 14;
inline constexpr std::uint8_t kPenaltyManual = 15;

struct RobotInfo {
  std::uint8_t penalty = kPenaltyNone;
  std::uint8_t secs_till_unpenalised = 0;
};

struct TeamInfo {
  std::uint8_t team_number = 0;
  std::uint8_t field_player_colour = 0;
  std::uint8_t goalkeeper_colour = 0;
  std::uint8_t goalkeeper = 1;
  std::uint8_t score = 0;
  std::uint8_t penalty_shot = 0;
  std::uint16_t single_shots = 0;
  std::uint16_t message_budget = 0;                 // team messages this team may still send in the game
  std::array<RobotInfo, kMaxNumPlayers> players{};  // players[n - 1] is player n
};

struct GameControlData {
  std::uint8_t packet_number = 0;
  std::uint8_t players_per_team = 5;
  std::uint8_t competition_phase = 0;
  std::uint8_t competition_type = 0;
  std::uint8_t game_phase = 0;
  GcState state = GcState::kInitial;
  GcSetPlay set_play = GcSetPlay::kNone;
  bool first_half = true;
  std::uint8_t kicking_team = kKickingTeamNone;
  std::int16_t secs_remaining = 600;
  std::int16_t secondary_time = 0;
  std::array<TeamInfo, 2> teams{};

  // The TeamInfo of `team_number`, or nullptr if this game is not that team's.
  const TeamInfo* team(int team_number) const;
  TeamInfo* team(int team_number);
};

// Validates and decodes one datagram. `our_team` (1..255) must be one of the two teams, else the
// packet is refused as kForeignTeam; our_team 0 accepts any game.
Parsed<GameControlData> parse_game_control(const std::uint8_t* data, std::size_t size, int our_team);
inline Parsed<GameControlData> parse_game_control(const std::vector<std::uint8_t>& bytes, int our_team) {
  return parse_game_control(bytes.data(), bytes.size(), our_team);
}

// The 118 bytes of `data` (the GameController's side; the simulator and tests send these).
std::vector<std::uint8_t> serialise_game_control(const GameControlData& data);

const char* gc_state_name(GcState state);  // "initial", "ready", ...

}  // namespace naoloop::spl
