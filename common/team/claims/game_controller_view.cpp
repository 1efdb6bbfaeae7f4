#include "team/claims/game_controller_view.h"

#include <algorithm>

namespace naoloop::claims {
namespace {

team::GameState state_of(spl::GcState s) {
  switch (s) {
    case spl::GcState::kReady:
      return team::GameState::kReady;
    case spl::GcState::kSet:
      return team::GameState::kSet;
    case spl::GcState::kPlaying:
      return team::GameState::kPlaying;
    case spl::GcState::kFinished:
      return team::GameState::kFinished;
    default:
      return team::GameState::kInitial;
  }
}

}  // namespace

void GameControllerView::update(const spl::GameControlData& data, double now_s) {
  const spl::TeamInfo* ours = data.team(our_team_);
  if (ours == nullptr) return;
  const team::GameState state = state_of(data.state);
  if (state == team::GameState::kPlaying && (!known_ || state_ != team::GameState::kPlaying))
    playing_since_s_ = now_s;
  known_ = true;
  state_ = state;
  our_kickoff_ = data.kicking_team == our_team_;
  set_play_ = data.set_play != spl::GcSetPlay::kNone;
  for (int p = 1; p <= players_ && p <= spl::kMaxNumPlayers && p <= team::kMaxPlayers; ++p)
    penalised_[static_cast<std::size_t>(p)] =
        ours->players[static_cast<std::size_t>(p - 1)].penalty != spl::kPenaltyNone;
  goalkeeper_ = ours->goalkeeper;
  budget_remaining_ = ours->message_budget;
  // Both halves: the second half's 600 s are still to come in the first.
  secs_left_ = std::max(0.0, static_cast<double>(data.secs_remaining)) + (data.first_half ? 600.0 : 0.0);
  received_s_ = now_s;
}

team::GameInfo GameControllerView::game(double now_s) const {
  team::GameInfo g;
  g.state = state_;
  g.our_kickoff = our_kickoff_;
  g.set_play_active = set_play_;
  g.secs_since_playing = state_ == team::GameState::kPlaying ? std::max(0.0, now_s - playing_since_s_) : 0.0;
  return g;
}

bool GameControllerView::in_play(int player) const {
  if (!known_ || player < 1 || player > players_ || player > team::kMaxPlayers) return false;
  return !penalised_[static_cast<std::size_t>(player)];
}

int GameControllerView::keeper() const { return in_play(goalkeeper_) ? goalkeeper_ : 0; }

int GameControllerView::lowest_in_play() const {
  for (int p = 1; p <= players_ && p <= team::kMaxPlayers; ++p) {
    if (in_play(p)) return p;
  }
  return 0;
}

double GameControllerView::game_secs_left(double now_s) const {
  return std::max(0.0, secs_left_ - (now_s - received_s_));
}

}  // namespace naoloop::claims
