#include "team/team_coordination/team_bridge.h"

namespace naoloop::team_coordination {

TeamBridge::TeamBridge(const TeamBridgeConfig& config)
    : config_(config), socket_(config.bind, config.broadcast, config.broadcast) {}

int TeamBridge::drain(TeammateTable& table, double now_s, std::chrono::milliseconds timeout) {
  int accepted = 0;
  auto wait = timeout;
  while (auto datagram = socket_.receive(wait)) {
    wait = std::chrono::milliseconds(0);
    if (datagram->truncated) {
      drops_.count(spl::DropReason::kWrongSize);
      continue;
    }
    const auto parsed = spl::decode_team_message(datagram->bytes, config_.team, config_.max_player);
    if (!parsed.ok) {
      drops_.count(parsed.reason);
      continue;
    }
    if (!table.receive(parsed.value, now_s)) {
      drops_.count(spl::DropReason::kStale);
      continue;
    }
    ++received_;
    ++accepted;
  }
  return accepted;
}

bool TeamBridge::send(spl::TeamMessage message) {
  message.team = static_cast<std::uint8_t>(config_.team);
  message.player = static_cast<std::uint8_t>(config_.player);
  message.sequence = sequence_;
  const auto bytes = spl::encode_team_message(message);
  if (!socket_.send_to(config_.destination, bytes)) return false;
  ++sequence_;
  ++sent_;
  return true;
}

}  // namespace naoloop::team_coordination
