#include "team/team_sim/team_relay.h"

#include <algorithm>
#include <tuple>

#include "team/claims/claims_message.h"
#include "team/spl/team_message.h"

namespace naoloop::team_sim {

TeamRelay::TeamRelay(const TeamRelayConfig& config)
    : config_(config), socket_(spl::Endpoint{"127.0.0.1", 0}) {}

void TeamRelay::set_robots(std::vector<spl::Endpoint> robots) {
  robots_ = std::move(robots);
  model_.emplace(ChannelConfig{config_.loss_rate, config_.delay_cycles, config_.message_budget, config_.seed},
                 static_cast<int>(robots_.size()));
}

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
    const int players = static_cast<int>(robots_.size());
    if (d->bytes.size() >= 2 && d->bytes[0] == 'N' && d->bytes[1] == 'C') {  // the claims protocol's
      const auto parsed = claims::decode_claims_message(d->bytes, config_.team, players);
      if (!parsed.ok) {
        drops_.count(parsed.reason);
        continue;
      }
      arrivals.push_back({parsed.value.player, parsed.value.sequence, std::move(d->bytes)});
      continue;
    }
    const auto parsed = spl::decode_team_message(d->bytes, config_.team, players);
    if (!parsed.ok) {
      drops_.count(parsed.reason);
      continue;
    }
    arrivals.push_back({parsed.value.player, parsed.value.sequence, std::move(d->bytes)});
  }
  std::sort(arrivals.begin(), arrivals.end(), [](const Arrival& a, const Arrival& b) {
    return std::tie(a.player, a.sequence) < std::tie(b.player, b.sequence);
  });
  if (!model_) return;
  std::vector<Delivery> deliveries;
  for (auto& a : arrivals) {
    if (!model_->admit(a.player, cycle + 1, &deliveries)) continue;
    bytes_accepted_ += static_cast<long long>(a.bytes.size());
    for (const Delivery& d : deliveries) pending_.push_back({d.due_cycle, d.receiver, a.bytes});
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
