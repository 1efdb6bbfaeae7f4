#include "team/claims/claims_message.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "team/spl/byte_io.h"
#include "team/spl/team_message.h"
#include "team/spl/wire_quantities.h"

namespace naoloop::claims {
namespace {

using spl::DropReason;
using spl::kMaxTheta;
using spl::kMaxX_mm;
using spl::kMaxY_mm;
using spl::quantise;
using spl::quantise_unsigned;
using spl::wrap_angle_rad;
using P = spl::Parsed<ClaimsMessage>;

constexpr char kMagic[2] = {'N', 'C'};
constexpr int kRoleNone = 8;

std::uint8_t player_byte(int player) {
  return static_cast<std::uint8_t>(player >= 0 && player <= kMaxMessagePlayers ? player : 0);
}

void write_state(spl::ByteWriter& out, const ClaimsMessage& m) {
  out.chars(kMagic, 2);
  out.u8(kClaimsMessageVersion);
  out.u8(m.team);
  out.u8(m.player);
  out.u16(m.sequence);
  out.u8(static_cast<std::uint8_t>((m.fallen ? 1 : 0) | (m.ball_seen ? 2 : 0)));
  out.i16(quantise(m.x_m, 1000.0, kMaxX_mm));
  out.i16(quantise(m.y_m, 1000.0, kMaxY_mm));
  out.i16(quantise(wrap_angle_rad(m.theta_rad), 1e4, kMaxTheta));
  out.u8(static_cast<std::uint8_t>(quantise_unsigned(m.pose_std_m, 100.0, 255)));
  out.u8(m.own_role <= kRoleNone ? m.own_role : kRoleNone);
  out.i16(m.ball_seen ? quantise(m.ball_x_m, 1000.0, kMaxX_mm) : 0);
  out.i16(m.ball_seen ? quantise(m.ball_y_m, 1000.0, kMaxY_mm) : 0);
  out.u8(m.ball_seen && m.ball_age_s < kInfoAgeMax_s
             ? static_cast<std::uint8_t>(quantise_unsigned(m.ball_age_s, 10.0, 254))
             : 255);
  out.u16(static_cast<std::uint16_t>(quantise_unsigned(m.own_time_to_ball_s, 100.0, 65535)));
}

void write_agreement(spl::ByteWriter& out, const ClaimsMessage& m) {
  out.u8(player_byte(m.leader.holder));
  out.u16(m.leader.sequence);
  out.u16(static_cast<std::uint16_t>(quantise_unsigned(m.leader.time_to_ball_s, 100.0, 65535)));
  out.u8(static_cast<std::uint8_t>(quantise_unsigned(m.leader.info_age_s, 10.0, 255)));
  out.u8(static_cast<std::uint8_t>(quantise_unsigned(m.leader.activate_in_s, 10.0, 255)));
  const PostsEpoch& e = m.posts;
  out.u16(e.epoch);
  out.u8(player_byte(e.authority));
  out.u8(static_cast<std::uint8_t>((e.situation & 3) | (e.leader2 ? 4 : 0)));
  out.u8(player_byte(e.leader));
  for (int p = 1; p <= kMaxMessagePlayers; ++p) {
    const int task = e.post[static_cast<std::size_t>(p)];
    out.u8(static_cast<std::uint8_t>(task >= 0 && task < kMaxMessagePlayers ? task + 1 : 0));
  }
  out.u8(static_cast<std::uint8_t>(quantise_unsigned(e.activate_in_s, 10.0, 255)));
  out.u8(player_byte(m.keeper));
}

}  // namespace

std::vector<std::uint8_t> encode_claims_message(const ClaimsMessage& m) {
  spl::ByteWriter out;
  write_state(out, m);
  write_agreement(out, m);
  return out.take();
}

namespace {

// Bytes 3.. of a datagram whose header, version and size were checked.
P read_fields(spl::ByteReader& in, int our_team, int max_player) {
  ClaimsMessage m;
  m.team = in.u8();
  m.player = in.u8();
  m.sequence = in.u16();
  const std::uint8_t flags = in.u8();
  const int x = in.i16(), y = in.i16(), theta = in.i16();
  const std::uint8_t pose_std = in.u8();
  m.own_role = in.u8();
  const int bx = in.i16(), by = in.i16();
  const std::uint8_t ball_age = in.u8();
  m.own_time_to_ball_s = in.u16() / 100.0;
  const int holder = in.u8();
  m.leader.sequence = in.u16();
  m.leader.time_to_ball_s = in.u16() / 100.0;
  m.leader.info_age_s = in.u8() / 10.0;
  m.leader.activate_in_s = in.u8() / 10.0;
  m.posts.epoch = in.u16();
  const int authority = in.u8();
  const std::uint8_t situation = in.u8();
  const int epoch_leader = in.u8();
  std::array<int, 6> posts{};
  for (int p = 1; p <= kMaxMessagePlayers; ++p) posts[static_cast<std::size_t>(p)] = in.u8();
  m.posts.activate_in_s = in.u8() / 10.0;
  const int keeper = in.u8();
  if (in.overrun()) return P::refuse(DropReason::kTruncated);

  if (m.team == 0 || m.team != our_team) return P::refuse(DropReason::kForeignTeam, "team");
  if (m.player < 1 || m.player > max_player) return P::refuse(DropReason::kBadPlayer, "player");
  if ((flags & ~0x03u) != 0) return P::refuse(DropReason::kFieldRange, "flags");
  if (std::abs(x) > kMaxX_mm) return P::refuse(DropReason::kFieldRange, "x");
  if (std::abs(y) > kMaxY_mm) return P::refuse(DropReason::kFieldRange, "y");
  if (std::abs(theta) > kMaxTheta) return P::refuse(DropReason::kFieldRange, "theta");
  if (m.own_role > kRoleNone) return P::refuse(DropReason::kFieldRange, "own_role");
  if (std::abs(bx) > kMaxX_mm) return P::refuse(DropReason::kFieldRange, "ball_x");
  if (std::abs(by) > kMaxY_mm) return P::refuse(DropReason::kFieldRange, "ball_y");
  m.fallen = (flags & 1u) != 0;
  m.ball_seen = (flags & 2u) != 0;
  if (!m.ball_seen && (bx != 0 || by != 0 || ball_age != 255))
    return P::refuse(DropReason::kFieldRange, "ball");
  if (holder > max_player) return P::refuse(DropReason::kFieldRange, "leader_holder");
  if (authority > max_player) return P::refuse(DropReason::kFieldRange, "authority");
  if ((situation & ~0x07u) != 0) return P::refuse(DropReason::kFieldRange, "situation");
  if (epoch_leader > max_player) return P::refuse(DropReason::kFieldRange, "epoch_leader");
  for (int p = 1; p <= kMaxMessagePlayers; ++p) {
    if (posts[static_cast<std::size_t>(p)] > kMaxMessagePlayers)
      return P::refuse(DropReason::kFieldRange, "posts");
    m.posts.post[static_cast<std::size_t>(p)] = posts[static_cast<std::size_t>(p)] - 1;
  }
  if (keeper > max_player) return P::refuse(DropReason::kFieldRange, "keeper");

  m.x_m = x / 1000.0;
  m.y_m = y / 1000.0;
  m.theta_rad = theta * 1e-4;
  m.pose_std_m = pose_std / 100.0;
  m.ball_x_m = bx / 1000.0;
  m.ball_y_m = by / 1000.0;
  m.ball_age_s = ball_age == 255 ? kBallAgeNever_s : ball_age / 10.0;
  m.leader.holder = holder;
  m.posts.authority = authority;
  m.posts.situation = situation & 3;
  m.posts.leader2 = (situation & 4u) != 0;
  m.posts.leader = epoch_leader;
  m.keeper = keeper;
  return P::accept(m);
}

}  // namespace

spl::Parsed<ClaimsMessage> decode_claims_message(const std::uint8_t* data, std::size_t size, int our_team,
                                                 int max_player) {
  if (size > spl::kTeamMessageMaxBytes) return P::refuse(DropReason::kWrongSize);
  if (size < 2) return P::refuse(DropReason::kTruncated);
  if (data[0] != kMagic[0] || data[1] != kMagic[1]) return P::refuse(DropReason::kBadHeader);
  if (size < 3) return P::refuse(DropReason::kTruncated);
  if (data[2] < kClaimsMessageVersion) return P::refuse(DropReason::kOldVersion, "version");
  if (data[2] > kClaimsMessageVersion) return P::refuse(DropReason::kNewerVersion, "version");
  if (size < kClaimsMessageSize) return P::refuse(DropReason::kTruncated);
  if (size > kClaimsMessageSize) return P::refuse(DropReason::kWrongSize);
  spl::ByteReader in(data + 3, size - 3);
  return read_fields(in, our_team, std::min(max_player, kMaxMessagePlayers));
}

}  // namespace naoloop::claims
