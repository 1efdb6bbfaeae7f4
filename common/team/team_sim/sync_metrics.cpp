#include "team/team_sim/sync_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace naoloop::team_sim {
namespace {

using team::GameState;
using team::Role;

constexpr double kAbaWindow_s = 5.0;
constexpr double kBallAtRest_mps = 0.02;

bool counted_state(GameState s) {
  return s == GameState::kReady || s == GameState::kSet || s == GameState::kPlaying;
}

using Decisions = std::array<std::optional<team::Assignment>, 6>;

// The players that decided this cycle, as a bit mask (bit p for player p), and how many.
std::uint32_t in_play_mask(const Decisions& decisions, int& count) {
  std::uint32_t in_play = 0;
  count = 0;
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    if (decisions[static_cast<std::size_t>(p)]) {
      in_play |= 1u << p;
      ++count;
    }
  }
  return in_play;
}

// Every robot that decided holds the same assignment (by hash).
bool all_agree(const Decisions& decisions) {
  bool same = true;
  std::uint32_t first = 0;
  bool have_first = false;
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    const auto& d = decisions[static_cast<std::size_t>(p)];
    if (!d) continue;
    if (!have_first) {
      first = d->hash();
      have_first = true;
    } else if (d->hash() != first) {
      same = false;
    }
  }
  return same;
}

// How many robots in play claim the GoalKeeper and the Leader.
struct Claims {
  int keepers = 0, leaders = 0;
};

Claims count_claims(const std::array<Role, 6>& role, const Decisions& decisions) {
  Claims c;
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    const Role r = role[static_cast<std::size_t>(p)];
    if (!decisions[static_cast<std::size_t>(p)]) continue;
    c.keepers += r == Role::kGoalKeeper ? 1 : 0;
    c.leaders += r == Role::kLeader ? 1 : 0;
  }
  return c;
}

// A robot in play claiming the Leader is within `reach_m` of the ball.
bool leader_at_ball(const std::array<Role, 6>& role, const Decisions& decisions, const WorldTruth& truth,
                    double reach_m) {
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    const auto i = static_cast<std::size_t>(p);
    if (!decisions[i] || role[i] != Role::kLeader) continue;
    const auto& r = truth.ours[i].pose;
    if (std::hypot(r.x_m - truth.ball_x_m, r.y_m - truth.ball_y_m) <= reach_m) return true;
  }
  return false;
}

}  // namespace

SyncMetricsRecorder::SyncMetricsRecorder(double cycle_s, double settle_s, double reach_m,
                                         double palang_duration_s)
    : cycle_s_(cycle_s),
      settle_s_(settle_s),
      reach_m_(reach_m),
      palang_duration_s_(palang_duration_s),
      validity_(cycle_s, team::default_formation()) {
  role_.fill(Role::kNone);
  role_before_.fill(Role::kNone);
  changed_s_.fill(-1e9);
}

void SyncMetricsRecorder::record(const team::GameInfo& game,
                                 const std::array<std::optional<team::Assignment>, 6>& decisions,
                                 const WorldTruth& truth) {
  time_s_ += cycle_s_;
  validity_.record(game, decisions, truth);
  const double t = time_s_;
  int in_play_count = 0;
  const std::uint32_t in_play = in_play_mask(decisions, in_play_count);
  const bool palang_window =
      game.state == GameState::kPlaying && game.our_kickoff && game.secs_since_playing < palang_duration_s_;
  if (!have_previous_ || game.state != previous_state_ || game.our_kickoff != previous_kickoff_ ||
      in_play != previous_in_play_ || palang_window != previous_palang_window_) {
    last_disturbance_s_ = t;
  }
  const bool counted = counted_state(game.state);

  // Role changes of each robot's own claim.
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    const auto i = static_cast<std::size_t>(p);
    const Role role = decisions[i] ? decisions[i]->role_of_player[i] : Role::kNone;
    const bool was_in_play = have_previous_ && (previous_in_play_ & (1u << p)) != 0;
    if (decisions[i] && was_in_play && role != role_[i]) {
      if (counted && t - last_disturbance_s_ > settle_s_) {
        ++flicker_;
        if (role == role_before_[i] && t - changed_s_[i] <= kAbaWindow_s) ++aba_;
      }
      role_before_[i] = role_[i];
      changed_s_[i] = t;
    }
    role_[i] = role;
  }

  if (counted) {
    ++counted_;
    counted_robot_minutes_ += in_play_count * cycle_s_ / 60.0;
    if (in_play_count >= 2) {
      ++with_two_;
      if (all_agree(decisions)) ++synced_;
    }
    const Claims claims = count_claims(role_, decisions);
    if (claims.keepers >= 2) ++two_keepers_;
    if (game.state == GameState::kPlaying) {
      if (claims.leaders == 0) ++no_leader_;
      if (claims.leaders >= 2) ++two_leaders_;
    }
  }

  // The Leader's time to the ball.
  const bool rolling = std::hypot(truth.ball_vx_mps, truth.ball_vy_mps) > kBallAtRest_mps;
  if (game.state == GameState::kPlaying) {
    if (previous_state_ != GameState::kPlaying || !have_previous_ || (ball_was_rolling_ && !rolling)) {
      episode_start_s_ = t;
    }
    if (episode_start_s_ >= 0.0 && !rolling && leader_at_ball(role_, decisions, truth, reach_m_)) {
      leader_times_s_.push_back(t - episode_start_s_);
      episode_start_s_ = -1.0;
    }
  } else {
    episode_start_s_ = -1.0;
  }
  ball_was_rolling_ = rolling;

  have_previous_ = true;
  previous_state_ = game.state;
  previous_kickoff_ = game.our_kickoff;
  previous_in_play_ = in_play;
  previous_palang_window_ = palang_window;
}

SyncMetrics SyncMetricsRecorder::finish(int messages_sent, int message_budget, long long bytes_sent,
                                        int refused) const {
  SyncMetrics m;
  m.validity = validity_.finish();
  m.messages_per_min = time_s_ > 0 ? messages_sent / (time_s_ / 60.0) : 0.0;
  m.bytes_per_message = bytes_sent < 0      ? std::numeric_limits<double>::quiet_NaN()
                        : messages_sent > 0 ? static_cast<double>(bytes_sent) / messages_sent
                                            : 0.0;
  m.budget_exceeded = refused + std::max(0, messages_sent - message_budget);
  m.cycles_counted = counted_;
  m.sync_rate = with_two_ > 0 ? static_cast<double>(synced_) / with_two_ : 1.0;
  m.flicker_per_min = counted_robot_minutes_ > 0 ? flicker_ / counted_robot_minutes_ : 0.0;
  m.aba_oscillations = aba_;
  m.cycles_without_leader = no_leader_;
  m.cycles_two_leaders = two_leaders_;
  m.cycles_two_keepers = two_keepers_;
  m.leader_episodes = static_cast<int>(leader_times_s_.size());
  if (leader_times_s_.empty()) {
    m.leader_time_to_ball_s = std::numeric_limits<double>::quiet_NaN();
  } else {
    std::vector<double> v = leader_times_s_;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    m.leader_time_to_ball_s = n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  }
  m.messages_sent = messages_sent;
  m.message_budget = message_budget;
  m.budget_used = message_budget > 0 ? static_cast<double>(messages_sent) / message_budget : 0.0;
  return m;
}

}  // namespace naoloop::team_sim
