#include "team/spl/return_data.h"

#include <cmath>

#include "team/spl/byte_io.h"
#include "team/spl/game_control_data.h"

namespace naoloop::spl {
namespace {

constexpr char kHeader[4] = {'R', 'G', 'r', 't'};

}  // namespace

Parsed<ReturnData> parse_return_data(const std::uint8_t* data, std::size_t size, int our_team) {
  using P = Parsed<ReturnData>;
  if (size < 4) return P::refuse(DropReason::kTruncated);
  for (int i = 0; i < 4; ++i) {
    if (data[i] != static_cast<std::uint8_t>(kHeader[i])) return P::refuse(DropReason::kBadHeader);
  }
  if (size < 5) return P::refuse(DropReason::kTruncated);
  if (data[4] < kReturnDataVersion) return P::refuse(DropReason::kOldVersion, "version");
  if (data[4] > kReturnDataVersion) return P::refuse(DropReason::kNewerVersion, "version");
  if (size < kReturnDataSize) return P::refuse(DropReason::kTruncated);
  if (size > kReturnDataSize) return P::refuse(DropReason::kWrongSize);
  ByteReader in(data + 5, size - 5);
  ReturnData r;
  r.player = in.u8();
  r.team = in.u8();
  const std::uint8_t fallen = in.u8();
  r.pose_x_mm = in.f32();
  r.pose_y_mm = in.f32();
  r.pose_theta_rad = in.f32();
  r.ball_age_s = in.f32();
  r.ball_x_mm = in.f32();
  r.ball_y_mm = in.f32();
  if (in.overrun()) return P::refuse(DropReason::kTruncated);
  if (r.team == 0) return P::refuse(DropReason::kFieldRange, "teamNum");
  if (our_team != 0 && r.team != our_team) return P::refuse(DropReason::kForeignTeam, "teamNum");
  if (r.player < 1 || r.player > kMaxNumPlayers) return P::refuse(DropReason::kBadPlayer, "playerNum");
  if (fallen > 1) return P::refuse(DropReason::kFieldRange, "fallen");
  r.fallen = fallen == 1;
  const float values[] = {r.pose_x_mm, r.pose_y_mm, r.pose_theta_rad, r.ball_age_s, r.ball_x_mm, r.ball_y_mm};
  for (const float v : values) {
    if (!std::isfinite(v)) return P::refuse(DropReason::kNotFinite, "pose/ball");
  }
  if (r.ball_age_s < -1.0f) return P::refuse(DropReason::kFieldRange, "ballAge");
  return P::accept(r);
}

std::vector<std::uint8_t> serialise_return_data(const ReturnData& r) {
  ByteWriter out;
  out.chars(kHeader, 4);
  out.u8(kReturnDataVersion);
  out.u8(r.player);
  out.u8(r.team);
  out.u8(r.fallen ? 1 : 0);
  out.f32(r.pose_x_mm);
  out.f32(r.pose_y_mm);
  out.f32(r.pose_theta_rad);
  out.f32(r.ball_age_s);
  out.f32(r.ball_x_mm);
  out.f32(r.ball_y_mm);
  return out.take();
}

}  // namespace naoloop::spl
