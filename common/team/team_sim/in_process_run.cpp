#include "team/team_sim/in_process_run.h"

#include <cmath>

namespace naoloop::team_sim {
namespace {

using team::GameState;

constexpr double kEarlyPlaying_s = 3.0;

}  // namespace

ChannelConfig InProcessTeam::channel_for(const InProcessConfig& config) {
  ChannelConfig c = config.channel;
  if (c.message_budget < 0) {
    c.message_budget = static_cast<int>(std::floor(config.budget_per_s * config.world.script.duration_s));
  }
  return c;
}

GameControllerFeedConfig InProcessTeam::feed_for(const InProcessConfig& config) {
  return feed_config_for(config.gc_loss ? config.channel.loss_rate : 0.0, config.channel.seed,
                         config.world.script.duration_s);
}

InProcessTeam::InProcessTeam(const InProcessConfig& config)
    : config_(config),
      world_(config.world),
      channel_(channel_for(config)),
      feed_(feed_for(config)),
      recorder_(config.world.cycle_s, 1.0, 0.3, config.formation.palang_duration_s) {
  recorder_.set_formation(config.formation);
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    team_robot::TeamRobotConfig r;
    r.method = config.method;
    r.formation = config.formation;
    r.player = p;
    r.team = kOurTeam;
    r.send = config.send;
    r.claims_send = config.claims_send;
    robots_.push_back(team_robot::make_team_robot(r));
  }
}

void InProcessTeam::step() {
  const double t = world_.time_s();
  const std::uint64_t cycle = world_.cycle();
  const auto packets = feed_.step(world_.game_controller(), t, cycle, channel_.budget_remaining());
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    const auto i = static_cast<std::size_t>(p);
    team_robot::TeamRobot& robot = *robots_[i - 1];
    if (packets[i]) {
      const auto parsed = spl::parse_game_control(*packets[i], kOurTeam);
      if (parsed.ok) robot.on_game_controller(parsed.value, t);
    }
    for (const Datagram& d : channel_.deliver(p, cycle)) robot.on_datagram(d.bytes, t);
  }
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    const auto i = static_cast<std::size_t>(p);
    const team::Assignment a = robots_[i - 1]->decide(world_.perception(p), t);
    if (world_.truth().ours[i].penalised) {
      decisions_[i].reset();
      world_decisions_[i] = {};
    } else {
      decisions_[i] = a;
      world_decisions_[i] = {a.role_of_player[i], a.target_of_player[i]};
    }
  }
  for (int p = 1; p <= team::kMaxPlayers; ++p) {
    if (auto bytes = robots_[static_cast<std::size_t>(p - 1)]->poll_send(t)) channel_.send(p, *bytes, cycle);
  }
  recorder_.record(world_.game_info(), decisions_, world_.truth());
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
