#include "team/team_sim/game_controller_feed.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "team/spl/message_budget.h"

namespace naoloop::team_sim {
namespace {

spl::GcState gc_state(team::GameState s) {
  switch (s) {
    case team::GameState::kReady:
      return spl::GcState::kReady;
    case team::GameState::kSet:
      return spl::GcState::kSet;
    case team::GameState::kPlaying:
      return spl::GcState::kPlaying;
    case team::GameState::kFinished:
      return spl::GcState::kFinished;
    default:
      return spl::GcState::kInitial;
  }
}

constexpr std::uint8_t kPenaltyPlayerPushing = 4;  // any SPL penalty code (1..10) will do

}  // namespace

GameControllerFeedConfig feed_config_for(double loss_rate, std::uint64_t channel_seed, double game_duration_s,
                                         int our_team) {
  GameControllerFeedConfig f;
  f.loss_rate = loss_rate;
  f.seed = channel_seed * 31 + 7;
  f.game_duration_s = game_duration_s;
  f.our_team = our_team;
  return f;
}

spl::GameControlData game_control_packet(const GameControllerModel& gc, double time_s, int budget_remaining,
                                         double game_duration_s, std::uint8_t packet_number, int our_team,
                                         int our_players) {
  const int their_team = our_team + 1;
  spl::GameControlData d;
  const team::GameInfo info = gc.info();
  d.packet_number = packet_number;
  d.players_per_team = team::kMaxPlayers;
  d.state = gc_state(info.state);
  d.first_half =
      gc.script().first_half;  // false: the run is the whole game, secsRemaining what is left of it
  d.kicking_team = static_cast<std::uint8_t>(info.our_kickoff ? our_team : their_team);
  d.secs_remaining = static_cast<std::int16_t>(std::clamp(std::ceil(game_duration_s - time_s), 0.0, 32767.0));
  for (int side = 0; side < 2; ++side) {
    spl::TeamInfo& t = d.teams[static_cast<std::size_t>(side)];
    t.team_number = static_cast<std::uint8_t>(side == 0 ? our_team : their_team);
    t.field_player_colour = static_cast<std::uint8_t>(side);
    t.goalkeeper_colour = static_cast<std::uint8_t>(side + 2);
    t.goalkeeper = static_cast<std::uint8_t>(side == 0 ? gc.goalkeeper() : 1);
    t.message_budget = static_cast<std::uint16_t>(side == 0 ? std::clamp(budget_remaining, 0, 65535)
                                                            : spl::kMessageBudgetPerGame);
    t.score = static_cast<std::uint8_t>(std::min(gc.score(side == 1), 255));
    for (int p = 1; p <= team::kMaxPlayers; ++p) {
      if (side == 0 && p > our_players) {
        t.players[static_cast<std::size_t>(p - 1)].penalty = spl::kPenaltySubstitute;
        continue;
      }
      if (!gc.penalised(p, side == 1)) continue;
      auto& robot = t.players[static_cast<std::size_t>(p - 1)];
      robot.penalty = kPenaltyPlayerPushing;
      robot.secs_till_unpenalised =
          static_cast<std::uint8_t>(std::clamp(gc.secs_till_unpenalised(p, side == 1), 0, 255));
    }
  }
  return d;
}

GameControllerFeed::GameControllerFeed(GameControllerFeedConfig config, int players)
    : config_(config),
      model_(ChannelConfig{config.loss_rate, 0, std::numeric_limits<int>::max(), config.seed}, players) {}

std::array<std::optional<std::vector<std::uint8_t>>, 6> GameControllerFeed::step(
    const GameControllerModel& gc, double time_s, std::uint64_t cycle, int budget_remaining) {
  std::array<std::optional<std::vector<std::uint8_t>>, 6> out;
  if (time_s < next_s_ - 1e-9) return out;
  next_s_ += config_.period_s;
  const auto bytes = spl::serialise_game_control(
      game_control_packet(gc, time_s, budget_remaining, config_.game_duration_s,
                          static_cast<std::uint8_t>(packets_), config_.our_team, config_.our_players));
  ++packets_;
  model_.admit(0, cycle, &scratch_);
  for (const Delivery& d : scratch_) out[static_cast<std::size_t>(d.receiver)] = bytes;
  return out;
}

}  // namespace naoloop::team_sim
