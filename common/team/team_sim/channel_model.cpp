#include "team/team_sim/channel_model.h"

#include <stdexcept>
#include <string>

namespace naoloop::team_sim {

std::uint64_t channel_seed(std::uint64_t seed, int loss_percent) {
  return seed * 1000003u + static_cast<std::uint64_t>(loss_percent);
}

ChannelModel::ChannelModel(ChannelConfig config, int players)
    : config_(config), players_(players), rng_(config.seed) {
  if (!(config.loss_rate >= 0.0 && config.loss_rate <= 1.0)) {
    throw std::invalid_argument("channel: loss_rate must be in [0, 1], got " +
                                std::to_string(config.loss_rate));
  }
  if (config.delay_cycles < 0) throw std::invalid_argument("channel: delay_cycles must be >= 0");
  if (config.message_budget < 0) throw std::invalid_argument("channel: message_budget must be >= 0");
}

bool ChannelModel::admit(int sender, std::uint64_t first_cycle, std::vector<Delivery>* out) {
  if (sender < 0 || sender > players_)
    throw std::invalid_argument("channel: no player " + std::to_string(sender));
  out->clear();
  if (sender > 0) {
    if (sent_ >= config_.message_budget) {
      ++refused_;
      return false;
    }
    ++sent_;
  }
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const std::uint64_t due = first_cycle + static_cast<std::uint64_t>(config_.delay_cycles);
  for (int receiver = 1; receiver <= players_; ++receiver) {
    const bool lost =
        uniform(rng_) < config_.loss_rate;  // drawn for every receiver: the stream stays aligned
    if (receiver != sender && lost) {
      ++lost_;
      continue;
    }
    out->push_back({receiver, due});
  }
  return true;
}

}  // namespace naoloop::team_sim
