#include "team/team_sim/validity_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "team/core/task_list.h"

namespace naoloop::team_sim {
namespace {

using team::GameState;
using team::Role;
using Decisions = std::array<std::optional<team::Assignment>, 6>;

bool counted_state(GameState s) {
  return s == GameState::kReady || s == GameState::kSet || s == GameState::kPlaying;
}

Role own_role(const Decisions& d, int p) {
  const auto i = static_cast<std::size_t>(p);
  return d[i] ? d[i]->role_of_player[i] : Role::kNone;
}

// Every robot in play names the same Leader (0 for none) in its assignment.
bool leader_views_agree(const Decisions& d) {
  int first = -1;
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    const auto& a = d[static_cast<std::size_t>(p)];
    if (!a) continue;
    int leader = 0;
    for (int q = 1; q <= team::kMaxPlayers; ++q) {
      if (a->role_of_player[static_cast<std::size_t>(q)] == Role::kLeader) leader = q;
    }
    if (first >= 0 && leader != first) return false;
    first = leader;
  }
  return true;
}

bool views_agree(const Decisions& d) {
  std::optional<std::uint32_t> first;
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    const auto& a = d[static_cast<std::size_t>(p)];
    if (!a) continue;
    if (first && *first != a->hash()) return false;
    first = a->hash();
  }
  return true;
}

int in_play_count(const Decisions& d) {
  int n = 0;
  for (int p = 1; p <= team::kMaxPlayers; ++p) n += d[static_cast<std::size_t>(p)] ? 1 : 0;
  return n;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace

ValidityRecorder::ValidityRecorder(double cycle_s, team::Formation formation)
    : cycle_s_(cycle_s), formation_(std::move(formation)) {}

bool ValidityRecorder::claims_valid(const team::GameInfo& game, const Decisions& d,
                                    const WorldTruth& truth) const {
  std::array<int, team::kNumRoles> claimed{};
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    if (d[static_cast<std::size_t>(p)]) ++claimed[static_cast<std::size_t>(own_role(d, p))];
  }
  const auto count = [&](Role r) { return claimed[static_cast<std::size_t>(r)]; };
  if (game.state == GameState::kPlaying && count(Role::kLeader) != 1) return false;
  for (int r = 0; r < team::kNumRoles; ++r) {
    if (static_cast<Role>(r) != Role::kNone && claimed[static_cast<std::size_t>(r)] > 1) return false;
  }
  const int keeper = truth.goalkeeper;
  const bool keeper_in_play =
      keeper >= 1 && keeper <= team::kMaxPlayers && d[static_cast<std::size_t>(keeper)];
  if (keeper_in_play && own_role(d, keeper) != Role::kGoalKeeper) return false;
  if (!keeper_in_play && count(Role::kGoalKeeper) > 0) return false;
  const int field = in_play_count(d) - (keeper_in_play ? 1 : 0);
  const auto tasks = team::active_tasks(formation_, team::situation_of(game, formation_), false, field);
  const bool defender_listed = std::any_of(tasks.begin(), tasks.end(),
                                           [](const team::TaskSpec& t) { return t.role == Role::kDefender; });
  return !defender_listed || count(Role::kDefender) == 1;
}

void ValidityRecorder::note_events(const team::GameInfo& game, const Decisions& d, const WorldTruth& truth) {
  std::uint32_t penalised = 0;
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    if (truth.ours[static_cast<std::size_t>(p)].penalised) penalised |= 1u << p;
  }
  bool event = have_previous_ && (game.state != previous_state_ || game.our_kickoff != previous_kickoff_ ||
                                  penalised != previous_penalised_ || truth.goalkeeper != previous_keeper_);
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    const bool leader = own_role(d, p) == Role::kLeader;
    if (game.state == GameState::kPlaying && leader && !was_leader_[static_cast<std::size_t>(p)] &&
        have_previous_ && previous_state_ == GameState::kPlaying)
      event = true;
    was_leader_[static_cast<std::size_t>(p)] = leader;
  }
  if (event && counted_state(game.state)) open_events_s_.push_back(time_s_);
  have_previous_ = true;
  previous_state_ = game.state;
  previous_kickoff_ = game.our_kickoff;
  previous_penalised_ = penalised;
  previous_keeper_ = truth.goalkeeper;
}

void ValidityRecorder::record(const team::GameInfo& game, const Decisions& d, const WorldTruth& truth) {
  time_s_ += cycle_s_;
  note_events(game, d, truth);
  if (!counted_state(game.state)) return;
  ++counted_;
  const bool valid = claims_valid(game, d, truth);
  valid_ += valid ? 1 : 0;
  if (valid && views_agree(d)) {
    for (double start_s : open_events_s_) reconverge_s_.push_back(time_s_ - start_s);
    open_events_s_.clear();
  }
  if (game.state != GameState::kPlaying) {
    two_leader_run_ = 0;
    return;
  }
  ++playing_;
  int leaders = 0;
  for (int p = 1; p <= team::kMaxPlayers; ++p) leaders += own_role(d, p) == Role::kLeader ? 1 : 0;
  one_leader_ += leaders == 1 ? 1 : 0;
  two_leader_run_ = leaders >= 2 ? two_leader_run_ + 1 : 0;
  longest_two_leader_run_ = std::max(longest_two_leader_run_, two_leader_run_);
  if (in_play_count(d) >= 2) {
    ++leader_sync_counted_;
    leader_sync_ += leader_views_agree(d) ? 1 : 0;
  }
}

ValidityFigures ValidityRecorder::finish() const {
  ValidityFigures f;
  f.valid_claims_rate = counted_ > 0 ? static_cast<double>(valid_) / counted_ : 1.0;
  f.one_leader_rate = playing_ > 0 ? static_cast<double>(one_leader_) / playing_ : 1.0;
  f.leader_view_sync =
      leader_sync_counted_ > 0 ? static_cast<double>(leader_sync_) / leader_sync_counted_ : 1.0;
  f.longest_two_leader_s = longest_two_leader_run_ * cycle_s_;
  f.reconverge_p50_s = percentile(reconverge_s_, 0.50);
  f.reconverge_p95_s = percentile(reconverge_s_, 0.95);
  f.reconverge_events = static_cast<int>(reconverge_s_.size());
  f.reconverge_samples_s = reconverge_s_;
  f.playing_cycles = playing_;
  return f;
}

}  // namespace naoloop::team_sim
