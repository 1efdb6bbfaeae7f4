#include "team/team_sim/lossy_channel.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace naoloop::team_sim {

LossyChannel::LossyChannel(ChannelConfig config, int players)
    : config_(config), players_(players), rng_(config.seed), queues_(static_cast<std::size_t>(players) + 1) {
  if (!(config.loss_rate >= 0.0 && config.loss_rate <= 1.0)) {
    throw std::invalid_argument("LossyChannel: loss_rate must be in [0, 1], got " +
                                std::to_string(config.loss_rate));
  }
  if (config.delay_cycles < 0) throw std::invalid_argument("LossyChannel: delay_cycles must be >= 0");
  if (config.message_budget < 0) throw std::invalid_argument("LossyChannel: message_budget must be >= 0");
}

bool LossyChannel::send(int player, const team::TeammateState& state, std::uint64_t cycle) {
  if (player < 1 || player > players_)
    throw std::invalid_argument("LossyChannel: no player " + std::to_string(player));
  if (sent_ >= config_.message_budget) {
    ++refused_;
    return false;
  }
  ++sent_;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const std::uint64_t due = cycle + static_cast<std::uint64_t>(config_.delay_cycles);
  for (int receiver = 1; receiver <= players_; ++receiver) {
    const bool lost =
        uniform(rng_) < config_.loss_rate;  // drawn for every receiver: the stream stays aligned
    if (receiver != player && lost) {
      ++lost_;
      continue;
    }
    queues_[static_cast<std::size_t>(receiver)].push_back({due, {player, cycle, state}});
  }
  return true;
}

std::vector<TeamMessage> LossyChannel::deliver(int player, std::uint64_t cycle) {
  std::vector<TeamMessage> out;
  if (player < 1 || player > players_) return out;
  auto& queue = queues_[static_cast<std::size_t>(player)];
  while (!queue.empty() && queue.front().due_cycle <= cycle) {
    out.push_back(queue.front().message);
    queue.pop_front();
  }
  return out;
}

}  // namespace naoloop::team_sim
