#include "team/team_coordination/team_bridge.h"

namespace naoloop::team_coordination {

TeamBridge::TeamBridge(const TeamBridgeConfig& config)
    : config_(config), socket_(config.bind, config.broadcast, config.broadcast) {}

int TeamBridge::drain(team_robot::TeamRobot& robot, double now_s, std::chrono::milliseconds timeout) {
  int accepted = 0;
  auto wait = timeout;
  while (auto datagram = socket_.receive(wait)) {
    wait = std::chrono::milliseconds(0);
    if (datagram->truncated) {
      drops_.count(spl::DropReason::kWrongSize);
      continue;
    }
    if (const auto refused = robot.on_datagram(datagram->bytes, now_s)) {
      drops_.count(*refused);
      continue;
    }
    ++received_;
    ++accepted;
  }
  return accepted;
}

bool TeamBridge::send(const std::vector<std::uint8_t>& bytes) {
  if (!socket_.send_to(config_.destination, bytes)) return false;
  ++sent_;
  return true;
}

}  // namespace naoloop::team_coordination
