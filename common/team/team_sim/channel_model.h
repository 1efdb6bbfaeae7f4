// The one model of the team channel, for every transport of the simulation (the in-process
// LossyChannel, the UDP TeamRelay of `naoloop sim-team`, the GameController's broadcast): SPL
// packets are UDP broadcasts on a shared WiFi. Each packet reaches each receiver independently with
// probability 1 - loss_rate, delay_cycles after its first possible cycle; a robot hears its own
// broadcast (never lost, same delay). The team's message budget is counted as the GameController
// does: a packet beyond it is refused (and counted). The losses are drawn for every receiver of every
// admitted packet, in the order packets are admitted, so a seed gives one run.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace naoloop::team_sim {

struct ChannelConfig {
  double loss_rate = 0.0;  // 0..1, per receiver
  int delay_cycles = 0;    // >= 0
  int message_budget = 1200;
  std::uint64_t seed = 1;
};

// The channel's seed for a run of world seed `seed` at `loss_percent`, the same in one process and over
// DDS, so a seed and a loss give one run on both.
std::uint64_t channel_seed(std::uint64_t seed, int loss_percent);

struct Delivery {
  int receiver = 0;  // player 1..players
  std::uint64_t due_cycle = 0;
};

class ChannelModel {
 public:
  // Throws std::invalid_argument for a loss rate outside [0, 1], a negative delay or budget.
  explicit ChannelModel(ChannelConfig config, int players);

  // One packet of `sender` (1..players; 0: from outside the team, e.g. the GameController, not
  // counted against the budget) that could first arrive at `first_cycle`. False when the budget is
  // spent (refused); else `out` holds the receivers it reaches with their due cycle.
  bool admit(int sender, std::uint64_t first_cycle, std::vector<Delivery>* out);

  int sent() const { return sent_; }
  int refused() const { return refused_; }
  int lost() const { return lost_; }  // receptions lost (one packet can be lost at several robots)
  int budget() const { return config_.message_budget; }
  int budget_remaining() const { return config_.message_budget - sent_; }
  int players() const { return players_; }
  const ChannelConfig& config() const { return config_; }

 private:
  ChannelConfig config_;
  int players_;
  std::mt19937_64 rng_;
  int sent_ = 0, refused_ = 0, lost_ = 0;
};

}  // namespace naoloop::team_sim
