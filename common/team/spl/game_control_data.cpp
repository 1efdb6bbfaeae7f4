#include "team/spl/game_control_data.h"

#include "team/spl/byte_io.h"

namespace naoloop::spl {
namespace {

constexpr char kHeader[4] = {'R', 'G', 'm', 'e'};
constexpr std::uint8_t kMaxColour = 9;

bool valid_penalty(std::uint8_t p) { return p <= 10 || p == kPenaltySubstitute || p == kPenaltyManual; }

}  // namespace

const TeamInfo* GameControlData::team(int team_number) const {
  for (const auto& t : teams) {
    if (t.team_number == team_number) return &t;
  }
  return nullptr;
}

TeamInfo* GameControlData::team(int team_number) {
  for (auto& t : teams) {
    if (t.team_number == team_number) return &t;
  }
  return nullptr;
}

Parsed<GameControlData> parse_game_control(const std::uint8_t* data, std::size_t size, int our_team) {
  using P = Parsed<GameControlData>;
  // The header first, so a stranger's short packet counts as a bad header rather than truncated.
  if (size < 4) return P::refuse(DropReason::kTruncated);
  for (int i = 0; i < 4; ++i) {
    if (data[i] != static_cast<std::uint8_t>(kHeader[i])) return P::refuse(DropReason::kBadHeader);
  }
  if (size < 5) return P::refuse(DropReason::kTruncated);
  if (data[4] < kGameControlVersion) return P::refuse(DropReason::kOldVersion, "version");
  if (data[4] > kGameControlVersion) return P::refuse(DropReason::kNewerVersion, "version");
  if (size < kGameControlSize) return P::refuse(DropReason::kTruncated);
  if (size > kGameControlSize) return P::refuse(DropReason::kWrongSize);

  ByteReader in(data + 5, size - 5);
  GameControlData d;
  d.packet_number = in.u8();
  d.players_per_team = in.u8();
  d.competition_phase = in.u8();
  d.competition_type = in.u8();
  d.game_phase = in.u8();
  const std::uint8_t state = in.u8();
  const std::uint8_t set_play = in.u8();
  const std::uint8_t first_half = in.u8();
  d.kicking_team = in.u8();
  d.secs_remaining = in.i16();
  d.secondary_time = in.i16();
  for (auto& t : d.teams) {
    t.team_number = in.u8();
    t.field_player_colour = in.u8();
    t.goalkeeper_colour = in.u8();
    t.goalkeeper = in.u8();
    t.score = in.u8();
    t.penalty_shot = in.u8();
    t.single_shots = in.u16();
    t.message_budget = in.u16();
    for (auto& p : t.players) {
      p.penalty = in.u8();
      p.secs_till_unpenalised = in.u8();
    }
  }
  if (in.overrun() || in.position() != kGameControlSize - 5) return P::refuse(DropReason::kTruncated);

  if (d.players_per_team < 1 || d.players_per_team > kMaxNumPlayers)
    return P::refuse(DropReason::kFieldRange, "playersPerTeam");
  if (d.competition_phase > 1) return P::refuse(DropReason::kFieldRange, "competitionPhase");
  if (d.competition_type > 3) return P::refuse(DropReason::kFieldRange, "competitionType");
  if (d.game_phase > 3) return P::refuse(DropReason::kFieldRange, "gamePhase");
  if (state > 5) return P::refuse(DropReason::kFieldRange, "state");
  if (set_play > 5) return P::refuse(DropReason::kFieldRange, "setPlay");
  if (first_half > 1) return P::refuse(DropReason::kFieldRange, "firstHalf");
  d.state = static_cast<GcState>(state);
  d.set_play = static_cast<GcSetPlay>(set_play);
  d.first_half = first_half == 1;
  if (d.teams[0].team_number == d.teams[1].team_number)
    return P::refuse(DropReason::kFieldRange, "teamNumber");
  if (d.kicking_team != kKickingTeamNone && d.kicking_team != d.teams[0].team_number &&
      d.kicking_team != d.teams[1].team_number)
    return P::refuse(DropReason::kFieldRange, "kickingTeam");
  for (const auto& t : d.teams) {
    if (t.field_player_colour > kMaxColour) return P::refuse(DropReason::kFieldRange, "fieldPlayerColour");
    if (t.goalkeeper_colour > kMaxColour) return P::refuse(DropReason::kFieldRange, "goalkeeperColour");
    if (t.goalkeeper > kMaxNumPlayers) return P::refuse(DropReason::kFieldRange, "goalkeeper");
    for (const auto& p : t.players) {
      if (!valid_penalty(p.penalty)) return P::refuse(DropReason::kFieldRange, "penalty");
    }
  }
  if (our_team != 0 && d.team(our_team) == nullptr) return P::refuse(DropReason::kForeignTeam, "teamNumber");
  return P::accept(d);
}

std::vector<std::uint8_t> serialise_game_control(const GameControlData& d) {
  ByteWriter out;
  out.chars(kHeader, 4);
  out.u8(kGameControlVersion);
  out.u8(d.packet_number);
  out.u8(d.players_per_team);
  out.u8(d.competition_phase);
  out.u8(d.competition_type);
  out.u8(d.game_phase);
  out.u8(static_cast<std::uint8_t>(d.state));
  out.u8(static_cast<std::uint8_t>(d.set_play));
  out.u8(d.first_half ? 1 : 0);
  out.u8(d.kicking_team);
  out.i16(d.secs_remaining);
  out.i16(d.secondary_time);
  for (const auto& t : d.teams) {
    out.u8(t.team_number);
    out.u8(t.field_player_colour);
    out.u8(t.goalkeeper_colour);
    out.u8(t.goalkeeper);
    out.u8(t.score);
    out.u8(t.penalty_shot);
    out.u16(t.single_shots);
    out.u16(t.message_budget);
    for (const auto& p : t.players) {
      out.u8(p.penalty);
      out.u8(p.secs_till_unpenalised);
    }
  }
  return out.take();
}

const char* gc_state_name(GcState state) {
  switch (state) {
    case GcState::kInitial:
      return "initial";
    case GcState::kReady:
      return "ready";
    case GcState::kSet:
      return "set";
    case GcState::kPlaying:
      return "playing";
    case GcState::kFinished:
      return "finished";
    case GcState::kStandby:
      return "standby";
  }
  return "unknown";
}

}  // namespace naoloop::spl
