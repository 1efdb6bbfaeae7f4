#include "team/spl/teammate_table.h"

#include <cstdint>

namespace naoloop::spl {

team::TeammateState state_of_message(const TeamMessage& m) {
  team::TeammateState s;
  s.player = m.player;
  s.pose = team::Pose2{m.x_m, m.y_m, m.theta_rad};
  s.pose_std_m = m.pose_std_m;
  s.ball_seen = m.ball_seen;
  s.ball_x_m = m.ball_x_m;
  s.ball_y_m = m.ball_y_m;
  s.ball_age_s = m.ball_age_s;
  s.fallen = m.fallen;
  s.penalised = m.penalised;
  s.intention = m.intention < kIntentionNone ? static_cast<team::Role>(m.intention) : team::Role::kNone;
  return s;
}

std::vector<team::TeammateState> TeammateTable::team(double now_s, const std::array<bool, 6>& penalised,
                                                     bool penalties_known) const {
  std::vector<team::TeammateState> out;
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    if (!latest_.held(p)) continue;
    team::TeammateState s = state_of_message(*latest_.held(p));
    s.heard_age_s = now_s - latest_.received_s(p);
    if (penalties_known) s.penalised = penalised[static_cast<std::size_t>(p)];
    out.push_back(s);
  }
  return out;
}

}  // namespace naoloop::spl
