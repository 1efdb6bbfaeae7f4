#include "team/team_coordination/game_controller_link.h"

namespace naoloop::team_coordination {

GameControllerLink::GameControllerLink(const spl::Endpoint& local, int team, std::uint16_t return_port)
    : socket_(local, false, true), team_(team), return_port_(return_port) {}

bool GameControllerLink::drain(std::chrono::milliseconds timeout) {
  bool any = false;
  auto wait = timeout;
  while (auto datagram = socket_.receive(wait)) {
    wait = std::chrono::milliseconds(0);
    if (datagram->truncated) {
      drops_.count(spl::DropReason::kWrongSize);
      continue;
    }
    const auto parsed = spl::parse_game_control(datagram->bytes, team_);
    if (!parsed.ok) {
      drops_.count(parsed.reason);
      continue;
    }
    latest_ = parsed.value;
    controller_ = datagram->sender;
    ++accepted_;
    any = true;
  }
  return any;
}

bool GameControllerLink::send_return(const spl::ReturnData& data) {
  if (!controller_) return false;
  const bool sent =
      socket_.send_to(spl::Endpoint{controller_->address, return_port_}, spl::serialise_return_data(data));
  if (sent) ++returns_sent_;
  return sent;
}

}  // namespace naoloop::team_coordination
