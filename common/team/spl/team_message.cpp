#include "team/spl/team_message.h"

#include <algorithm>
#include <cmath>

#include "team/spl/byte_io.h"
#include "team/spl/wire_quantities.h"

namespace naoloop::spl {
namespace {

constexpr char kMagic[2] = {'N', 'L'};

}  // namespace

std::vector<std::uint8_t> encode_team_message(const TeamMessage& m) {
  ByteWriter out;
  out.chars(kMagic, 2);
  out.u8(kTeamMessageVersion);
  out.u8(m.team);
  out.u8(m.player);
  out.u16(m.sequence);
  out.u8(static_cast<std::uint8_t>((m.fallen ? 1 : 0) | (m.penalised ? 2 : 0) | (m.ball_seen ? 4 : 0)));
  out.u8(m.intention <= kIntentionNone ? m.intention : kIntentionNone);
  out.i16(quantise(m.x_m, 1000.0, kMaxX_mm));
  out.i16(quantise(m.y_m, 1000.0, kMaxY_mm));
  out.i16(quantise(wrap_angle_rad(m.theta_rad), 1e4, kMaxTheta));
  out.u8(static_cast<std::uint8_t>(quantise_unsigned(m.pose_std_m, 100.0, 255)));
  out.i16(m.ball_seen ? quantise(m.ball_x_m, 1000.0, kMaxX_mm) : 0);
  out.i16(m.ball_seen ? quantise(m.ball_y_m, 1000.0, kMaxY_mm) : 0);
  out.u8(m.ball_seen && m.ball_age_s <= kBallAgeMax_s
             ? static_cast<std::uint8_t>(quantise_unsigned(m.ball_age_s, 10.0, 255))
             : 255);
  out.u32(m.assignment_hash);
  out.u16(m.decision_cycle);
  return out.take();
}

Parsed<TeamMessage> decode_team_message(const std::uint8_t* data, std::size_t size, int our_team,
                                        int max_player) {
  using P = Parsed<TeamMessage>;
  if (size > kTeamMessageMaxBytes) return P::refuse(DropReason::kWrongSize);
  if (size < 2) return P::refuse(DropReason::kTruncated);
  if (data[0] != kMagic[0] || data[1] != kMagic[1]) return P::refuse(DropReason::kBadHeader);
  if (size < 3) return P::refuse(DropReason::kTruncated);
  if (data[2] < kTeamMessageVersion) return P::refuse(DropReason::kOldVersion, "version");
  if (data[2] > kTeamMessageVersion) return P::refuse(DropReason::kNewerVersion, "version");
  if (size < kTeamMessageSize) return P::refuse(DropReason::kTruncated);
  if (size > kTeamMessageSize) return P::refuse(DropReason::kWrongSize);
  ByteReader in(data + 3, size - 3);
  TeamMessage m;
  m.team = in.u8();
  m.player = in.u8();
  m.sequence = in.u16();
  const std::uint8_t flags = in.u8();
  m.intention = in.u8();
  const int x = in.i16(), y = in.i16(), theta = in.i16();
  const std::uint8_t pose_std = in.u8();
  const int bx = in.i16(), by = in.i16();
  const std::uint8_t age = in.u8();
  m.assignment_hash = in.u32();
  m.decision_cycle = in.u16();
  if (in.overrun()) return P::refuse(DropReason::kTruncated);

  if (m.team == 0 || m.team != our_team) return P::refuse(DropReason::kForeignTeam, "team");
  if (m.player < 1 || m.player > max_player) return P::refuse(DropReason::kBadPlayer, "player");
  if ((flags & ~0x07u) != 0) return P::refuse(DropReason::kFieldRange, "flags");
  if (m.intention > kIntentionNone) return P::refuse(DropReason::kFieldRange, "intention");
  if (std::abs(x) > kMaxX_mm) return P::refuse(DropReason::kFieldRange, "x");
  if (std::abs(y) > kMaxY_mm) return P::refuse(DropReason::kFieldRange, "y");
  if (std::abs(theta) > kMaxTheta) return P::refuse(DropReason::kFieldRange, "theta");
  m.fallen = (flags & 1u) != 0;
  m.penalised = (flags & 2u) != 0;
  m.ball_seen = (flags & 4u) != 0;
  if (std::abs(bx) > kMaxX_mm) return P::refuse(DropReason::kFieldRange, "ball_x");
  if (std::abs(by) > kMaxY_mm) return P::refuse(DropReason::kFieldRange, "ball_y");
  if (!m.ball_seen && (bx != 0 || by != 0 || age != 255)) return P::refuse(DropReason::kFieldRange, "ball");
  m.x_m = x / 1000.0;
  m.y_m = y / 1000.0;
  m.theta_rad = theta * 1e-4;
  m.pose_std_m = pose_std / 100.0;
  m.ball_x_m = bx / 1000.0;
  m.ball_y_m = by / 1000.0;
  m.ball_age_s = age == 255 ? kBallAgeNever_s : age / 10.0;
  return P::accept(m);
}

}  // namespace naoloop::spl
