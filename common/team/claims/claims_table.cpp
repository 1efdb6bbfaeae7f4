#include "team/claims/claims_table.h"

#include <cstdint>

namespace naoloop::claims {

team::TeammateState ClaimsTable::state(int player, double now_s, const team::Pose2& stand_in) const {
  team::TeammateState s;
  s.player = player;
  if (!latest_.held(player)) {
    s.pose = stand_in;
    s.pose_std_m = 1.0;
    s.heard_age_s = 1e9;
    return s;
  }
  const ClaimsMessage& m = *latest_.held(player);
  s.pose = {m.x_m, m.y_m, m.theta_rad};
  s.pose_std_m = m.pose_std_m;
  s.ball_seen = m.ball_seen;
  s.ball_x_m = m.ball_x_m;
  s.ball_y_m = m.ball_y_m;
  s.heard_age_s = now_s - latest_.received_s(player);
  s.ball_age_s = m.ball_seen ? m.ball_age_s + s.heard_age_s : kBallAgeNever_s;
  s.fallen = m.fallen;
  s.intention = static_cast<team::Role>(m.own_role <= 8 ? m.own_role : 8);
  return s;
}

}  // namespace naoloop::claims
