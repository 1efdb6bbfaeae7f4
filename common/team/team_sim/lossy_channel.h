// The team channel model: SPL team messages are UDP broadcasts on a shared WiFi. Each message reaches
// each other robot independently with probability 1 - loss_rate, delay_cycles cycles after it was sent;
// the sender hears its own broadcast (never lost, same delay), so at no loss every robot holds the same
// messages. The team's message budget is enforced: a send beyond it is refused (and counted).
// Deterministic for a seed (the losses are drawn at send time, so the order of deliver() calls does
// not matter).
#pragma once

#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include "team/core/team_state.h"

namespace naoloop::team_sim {

struct ChannelConfig {
  double loss_rate = 0.0;  // 0..1, per receiver
  int delay_cycles = 0;    // >= 0
  int message_budget = 1200;
  std::uint64_t seed = 1;
};

struct TeamMessage {
  int sender = 0;
  std::uint64_t sent_cycle = 0;
  team::TeammateState state;
};

class LossyChannel {
 public:
  explicit LossyChannel(ChannelConfig config, int players = team::kMaxPlayers);

  // Broadcasts `state` from `player` at `cycle`; false (nothing sent) when the budget is spent.
  bool send(int player, const team::TeammateState& state, std::uint64_t cycle);
  // The messages that reach `player` at `cycle` (due at or before it, oldest first), removed.
  std::vector<TeamMessage> deliver(int player, std::uint64_t cycle);

  int sent() const { return sent_; }
  int refused() const { return refused_; }
  int lost() const { return lost_; }  // receptions lost (one message can be lost at several robots)
  int budget() const { return config_.message_budget; }
  int budget_remaining() const { return config_.message_budget - sent_; }
  const ChannelConfig& config() const { return config_; }

 private:
  struct Pending {
    std::uint64_t due_cycle;
    TeamMessage message;
  };
  ChannelConfig config_;
  int players_;
  std::mt19937_64 rng_;
  std::vector<std::deque<Pending>> queues_;  // per receiver [0..players]
  int sent_ = 0, refused_ = 0, lost_ = 0;
};

}  // namespace naoloop::team_sim
