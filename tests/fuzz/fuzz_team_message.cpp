// The team message (common/team/spl/team_message.h): every input is refused with a reason or accepted
// with every field in its documented range, and an accepted message encodes to one that decodes to
// the same values. The first byte is our team, the rest the message.
#include <cmath>
#include <cstdlib>

#include "team/spl/team_message.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const int team = data[0];
  const auto parsed = naoloop::spl::decode_team_message(data + 1, size - 1, team, 5);
  if (!parsed.ok) return 0;
  const auto& m = parsed.value;
  if (m.team != team || m.player < 1 || m.player > 5 || m.intention > naoloop::spl::kIntentionNone)
    std::abort();
  if (std::abs(m.x_m) > naoloop::spl::kFieldHalfLengthLimit_m ||
      std::abs(m.y_m) > naoloop::spl::kFieldHalfWidthLimit_m)
    std::abort();
  const auto again = naoloop::spl::decode_team_message(naoloop::spl::encode_team_message(m), team, 5);
  if (!again.ok) std::abort();
  const auto& a = again.value;
  if (a.sequence != m.sequence || a.x_m != m.x_m || a.y_m != m.y_m || a.ball_x_m != m.ball_x_m ||
      a.ball_age_s != m.ball_age_s || a.assignment_hash != m.assignment_hash || a.ball_seen != m.ball_seen ||
      std::abs(std::remainder(a.theta_rad - m.theta_rad, 2 * M_PI)) > 2e-4)
    std::abort();
  return 0;
}
