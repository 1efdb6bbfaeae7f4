#include "team/team_sim/in_process_run.h"

#include <cmath>

namespace naoloop::team_sim {
namespace {

using team::GameState;

constexpr double kEarlyPlaying_s = 3.0;

bool sending_state(GameState s) {
  return s == GameState::kReady || s == GameState::kSet || s == GameState::kPlaying;
}

}  // namespace

ChannelConfig InProcessTeam::channel_for(const InProcessConfig& config) {
  ChannelConfig c = config.channel;
  if (c.message_budget < 0) {
    c.message_budget = static_cast<int>(std::floor(config.budget_per_s * config.world.script.duration_s));
  }
  return c;
}

InProcessTeam::InProcessTeam(const InProcessConfig& config)
    : config_(config),
      world_(config.world),
      channel_(channel_for(config)),
      recorder_(config.world.cycle_s, 1.0, 0.3, config.formation.palang_duration_s) {
  for (int p = 1; p <= team::kMaxPlayers; ++p) assigners_.emplace_back(config.formation, config.method, p);
  for (SendPolicy& policy : policies_) policy = SendPolicy(config.send);
}

void InProcessTeam::step() {
  const double t = world_.time_s();
  const std::uint64_t cycle = world_.cycle();
  const team::GameInfo game = world_.game_info();
  std::array<bool, 6> penalised{};
  for (int p = 1; p <= team::kMaxPlayers; ++p)
    penalised[static_cast<std::size_t>(p)] = world_.truth().ours[static_cast<std::size_t>(p)].penalised;

  if (sending_state(game.state)) {
    const double remaining_s = config_.world.script.duration_s - t;
    for (int p = 1; p <= team::kMaxPlayers; ++p) {
      const auto i = static_cast<std::size_t>(p);
      if (penalised[i]) continue;
      team::TeammateState s = world_.perception(p);
      s.intention = decisions_[i] ? decisions_[i]->role_of_player[i] : team::Role::kNone;
      if (policies_[i].should_send(s, t, channel_.budget_remaining(), remaining_s) &&
          channel_.send(p, s, cycle)) {
        policies_[i].sent(s, t);
      }
    }
  }
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    const auto i = static_cast<std::size_t>(p);
    for (const TeamMessage& m : channel_.deliver(p, cycle)) inboxes_[i].receive(m, t);
  }
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    const auto i = static_cast<std::size_t>(p);
    // A penalised robot keeps deciding (so its hysteresis follows the team) but is out of play.
    const team::Assignment a = assigners_[i - 1].decide(inboxes_[i].team(t, penalised), game, t);
    if (penalised[i]) {
      decisions_[i].reset();
      world_decisions_[i] = {};
    } else {
      decisions_[i] = a;
      world_decisions_[i] = {a.role_of_player[i], a.target_of_player[i]};
    }
  }
  recorder_.record(game, decisions_, world_.truth());
  world_.step(world_decisions_);
}

FieldSnapshot InProcessTeam::snapshot() const {
  FieldSnapshot s;
  s.time_s = world_.time_s();
  s.game = world_.game_info();
  s.truth = world_.truth();
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    const auto i = static_cast<std::size_t>(p);
    s.claimed[i] = decisions_[i] ? decisions_[i]->role_of_player[i] : team::Role::kNone;
    s.has_target[i] = decisions_[i] && s.claimed[i] != team::Role::kNone;
    if (s.has_target[i]) s.target[i] = decisions_[i]->target_of_player[i];
  }
  return s;
}

InProcessResult run_in_process(const InProcessConfig& config) {
  InProcessTeam team(config);
  InProcessResult result;
  bool seen_set = false;
  double first_playing_s = -1.0;
  while (!team.finished()) {
    team.step();
    const team::GameInfo game = team.world().game_info();
    // After step() the world is one cycle on; the snapshot pairs the new world with the decisions
    // that moved it.
    if (!seen_set && game.state == GameState::kReady) result.end_of_ready = team.snapshot();
    if (game.state == GameState::kSet) seen_set = true;
    if (game.state == GameState::kPlaying && first_playing_s < 0.0) first_playing_s = team.world().time_s();
    if (first_playing_s >= 0.0 && !result.early_playing &&
        team.world().time_s() >= first_playing_s + kEarlyPlaying_s) {
      result.early_playing = team.snapshot();
    }
  }
  result.metrics = team.metrics();
  return result;
}

}  // namespace naoloop::team_sim
