#include "team/core/team_snapshot.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace naoloop::team {

TeamSnapshot make_snapshot(const std::vector<TeammateState>& team, const GameInfo& game,
                           const Formation& formation) {
  std::array<const TeammateState*, kMaxPlayers + 1> latest{};
  for (const TeammateState& s : team) {
    if (s.player < 1 || s.player > kMaxPlayers) continue;
    if (std::isnan(s.heard_age_s) || s.heard_age_s > formation.teammate_timeout_s) continue;
    const TeammateState*& held = latest[static_cast<std::size_t>(s.player)];
    if (held == nullptr || s.heard_age_s < held->heard_age_s) held = &s;  // (a negative age: just heard)
  }
  TeamSnapshot snap;
  for (int p = 1; p <= kMaxPlayers; ++p) {
    const TeammateState* s = latest[static_cast<std::size_t>(p)];
    if (s == nullptr || s->penalised) continue;
    snap.active.push_back(*s);
    if (p == 1) snap.keeper_active = true;
  }
  if (game.state != GameState::kPlaying) return snap;  // the kick-off: the ball is on the centre mark
  double best_age_s = 0.0;
  for (const TeammateState& s : snap.active) {
    if (!s.ball_seen || !std::isfinite(s.ball_x_m) || !std::isfinite(s.ball_y_m)) continue;
    const double age_s = std::max(0.0, s.ball_age_s) + std::max(0.0, s.heard_age_s);
    if (snap.ball_source_player == 0 || age_s < best_age_s) {
      best_age_s = age_s;
      snap.ball_source_player = s.player;
      snap.ball_x_m = s.ball_x_m;
      snap.ball_y_m = s.ball_y_m;
    }
  }
  return snap;
}

}  // namespace naoloop::team
