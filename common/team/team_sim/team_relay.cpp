#include "team/team_sim/team_relay.h"

#include <algorithm>
#include <tuple>

#include "team/spl/team_message.h"

namespace naoloop::team_sim {

TeamRelay::TeamRelay(const TeamRelayConfig& config)
    : config_(config), socket_(spl::Endpoint{"127.0.0.1", 0}), rng_(config.seed * 7919 + 17) {}

void TeamRelay::collect(std::uint64_t cycle) {
  struct Arrival {
    int player;
    std::uint16_t sequence;
    std::vector<std::uint8_t> bytes;
  };
  std::vector<Arrival> arrivals;
  while (auto d = socket_.receive(std::chrono::milliseconds(0))) {
    if (d->truncated) {
      drops_.count(spl::DropReason::kWrongSize);
      continue;
    }
    const auto parsed = spl::decode_team_message(d->bytes, config_.team, static_cast<int>(robots_.size()));
    if (!parsed.ok) {
      drops_.count(parsed.reason);
      continue;
    }
    arrivals.push_back({parsed.value.player, parsed.value.sequence, std::move(d->bytes)});
  }
  std::sort(arrivals.begin(), arrivals.end(), [](const Arrival& a, const Arrival& b) {
    return std::tie(a.player, a.sequence) < std::tie(b.player, b.sequence);
  });
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (auto& a : arrivals) {
    if (accepted_ >= config_.message_budget) {
      ++over_budget_;
      continue;
    }
    ++accepted_;
    for (int receiver = 1; receiver <= static_cast<int>(robots_.size()); ++receiver) {
      const double draw = uniform(rng_);  // drawn for every receiver, so losses do not shift
      if (receiver != a.player && draw < config_.loss_rate) {
        ++lost_;
        continue;
      }
      pending_.push_back({cycle + 1 + static_cast<std::uint64_t>(config_.delay_cycles), receiver, a.bytes});
    }
  }
}

void TeamRelay::deliver(std::uint64_t cycle) {
  std::deque<Pending> later;
  for (auto& p : pending_) {
    if (p.due_cycle > cycle) {
      later.push_back(std::move(p));
      continue;
    }
    if (socket_.send_to(robots_[static_cast<std::size_t>(p.receiver - 1)], p.bytes)) ++forwarded_;
  }
  pending_.swap(later);
}

}  // namespace naoloop::team_sim
