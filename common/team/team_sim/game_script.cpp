#include "team/team_sim/game_script.h"

#include <algorithm>
#include <cmath>

namespace naoloop::team_sim {
namespace {

using team::GameState;

GameEvent state_event(double time_s, GameState state, bool our_kickoff) {
  GameEvent e;
  e.time_s = time_s;
  e.kind = GameEventKind::kState;
  e.state = state;
  e.our_kickoff = our_kickoff;
  return e;
}

GameEvent robot_event(double time_s, GameEventKind kind, int player, bool opponent, double duration_s) {
  GameEvent e;
  e.time_s = time_s;
  e.kind = kind;
  e.player = player;
  e.opponent = opponent;
  e.duration_s = duration_s;
  return e;
}

}  // namespace

GameScript default_script(double duration_s) {
  GameScript s;
  s.duration_s = duration_s;
  // The scripted events at fractions of the time after the first kick-off.
  const double kickoff_s = kFirstKickoff_s;
  const auto at = [&](double fraction) {
    return kickoff_s + fraction * std::max(0.0, duration_s - kickoff_s);
  };
  s.events = {state_event(0.0, GameState::kInitial, true),
              state_event(2.0, GameState::kReady, true),
              state_event(22.0, GameState::kSet, true),
              state_event(kickoff_s, GameState::kPlaying, true),
              robot_event(at(0.2), GameEventKind::kFall, 4, false, 6.0),
              robot_event(at(0.3), GameEventKind::kPenalty, 3, false, 30.0),
              robot_event(at(0.35), GameEventKind::kPenalty, 2, true, 30.0),
              state_event(at(0.5), GameState::kReady, false),
              state_event(at(0.5) + 20.0, GameState::kSet, false),
              state_event(at(0.5) + 25.0, GameState::kPlaying, false),
              robot_event(at(0.75), GameEventKind::kPenalty, 1, false, 20.0)};
  std::stable_sort(s.events.begin(), s.events.end(),
                   [](const GameEvent& a, const GameEvent& b) { return a.time_s < b.time_s; });
  return s;
}

GameScript half_script(double duration_s) {
  GameScript s;
  s.duration_s = duration_s;
  s.first_half = true;
  s.ready_s = 0.05 * duration_s;
  s.set_s = 0.02 * duration_s;
  const auto at = [&](double fraction) { return fraction * duration_s; };
  GameEvent goal;
  goal.time_s = at(0.5);
  goal.kind = GameEventKind::kGoal;
  s.events = {state_event(0.0, GameState::kInitial, true),
              state_event(at(0.02), GameState::kReady, true),
              state_event(at(0.07), GameState::kSet, true),
              state_event(at(0.09), GameState::kPlaying, true),
              robot_event(at(0.25), GameEventKind::kPenalty, 3, false, at(0.075)),
              goal,
              state_event(at(0.98), GameState::kFinished, false)};
  return s;
}

GameControllerModel::GameControllerModel(GameScript script) : script_(std::move(script)) {
  std::stable_sort(script_.events.begin(), script_.events.end(),
                   [](const GameEvent& a, const GameEvent& b) { return a.time_s < b.time_s; });
  advance(0.0, false, false);
}

void GameControllerModel::set_state(GameState state, bool our_kickoff, double time_s) {
  if (state != info_.state || our_kickoff != info_.our_kickoff) state_changed_ = true;
  if (state == GameState::kPlaying && info_.state != GameState::kPlaying) playing_since_s_ = time_s;
  info_.state = state;
  info_.our_kickoff = our_kickoff;
}

void GameControllerModel::goal(bool for_us) {
  if (info_.state != GameState::kPlaying) return;
  ++score_[for_us ? 0 : 1];
  set_state(GameState::kReady, !for_us, time_s_);  // the team that conceded kicks off
  goal_ready_until_s_ = time_s_ + script_.ready_s;
  goal_set_until_s_ = goal_ready_until_s_ + script_.set_s;
}

void GameControllerModel::advance(double time_s, bool goal_for_us, bool goal_for_them) {
  time_s_ = std::max(time_s_, time_s);
  state_changed_ = false;
  if (goal_for_us || goal_for_them) goal(!goal_for_them);  // both: theirs counts (we kick off)
  if (goal_ready_until_s_ >= 0.0 && info_.state == GameState::kReady && time_s_ >= goal_ready_until_s_) {
    set_state(GameState::kSet, info_.our_kickoff, time_s_);
  }
  if (goal_set_until_s_ >= 0.0 && info_.state == GameState::kSet && time_s_ >= goal_set_until_s_) {
    set_state(GameState::kPlaying, info_.our_kickoff, time_s_);
    goal_ready_until_s_ = goal_set_until_s_ = -1.0;
  }
  while (next_event_ < script_.events.size() && script_.events[next_event_].time_s <= time_s_ + 1e-9) {
    const GameEvent& e = script_.events[next_event_++];
    const int side = e.opponent ? 1 : 0;
    const bool valid_player = e.player >= 1 && e.player <= team::kMaxPlayers;
    switch (e.kind) {
      case GameEventKind::kState:
        goal_ready_until_s_ = goal_set_until_s_ = -1.0;
        set_state(e.state, e.our_kickoff, e.time_s);
        break;
      case GameEventKind::kPenalty:
        if (valid_player) penalised_until_s_[side][e.player] = e.time_s + e.duration_s;
        break;
      case GameEventKind::kFall:
        if (valid_player) fallen_until_s_[side][e.player] = e.time_s + e.duration_s;
        break;
      case GameEventKind::kGoal:
        goal(!e.opponent);
        break;
    }
  }
  info_.secs_since_playing = info_.state == GameState::kPlaying ? time_s_ - playing_since_s_ : 0.0;
}

team::GameInfo GameControllerModel::info() const { return info_; }

void GameControllerModel::penalise(int player, bool opponent, double duration_s) {
  if (player < 1 || player > team::kMaxPlayers || !(duration_s > 0.0)) return;
  penalised_until_s_[opponent ? 1 : 0][player] = time_s_ + duration_s;
}

bool GameControllerModel::penalised(int player, bool opponent) const {
  if (player < 1 || player > team::kMaxPlayers) return false;
  return time_s_ < penalised_until_s_[opponent ? 1 : 0][player] - 1e-9;
}

int GameControllerModel::goalkeeper() const {
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    if (!penalised(p, false)) return p;
  }
  return 0;
}

int GameControllerModel::secs_till_unpenalised(int player, bool opponent) const {
  if (!penalised(player, opponent)) return 0;
  return static_cast<int>(std::ceil(penalised_until_s_[opponent ? 1 : 0][player] - time_s_ - 1e-9));
}

bool GameControllerModel::fallen(int player, bool opponent) const {
  if (player < 1 || player > team::kMaxPlayers) return false;
  return time_s_ < fallen_until_s_[opponent ? 1 : 0][player] - 1e-9;
}

}  // namespace naoloop::team_sim
