// The robot's side of the GameController: receives RoboCupGameControlData on the GameController
// port (every field validated; refused packets counted by reason and dropped) and sends return
// data to the sender of the last accepted packet, on the return port.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>

#include "team/spl/drop_reason.h"
#include "team/spl/game_control_data.h"
#include "team/spl/return_data.h"
#include "team/spl/udp_socket.h"

namespace naoloop::team_coordination {

class GameControllerLink {
 public:
  // Binds `local` (the GameController port; port 0: any); accepts packets of `team` only.
  GameControllerLink(const spl::Endpoint& local, int team, std::uint16_t return_port);

  // Handles the packets waiting now (waits up to `timeout` for the first). True if one was accepted.
  bool drain(std::chrono::milliseconds timeout);
  // The last accepted packet.
  const std::optional<spl::GameControlData>& latest() const { return latest_; }
  // Sends return data to the last accepted packet's sender (nothing before one was accepted).
  bool send_return(const spl::ReturnData& data);

  const spl::DropCounters& drops() const { return drops_; }
  std::uint64_t accepted() const { return accepted_; }
  std::uint64_t returns_sent() const { return returns_sent_; }
  spl::Endpoint local() const { return socket_.local(); }
  int fd() const { return socket_.fd(); }

 private:
  spl::UdpSocket socket_;
  int team_;
  std::uint16_t return_port_;
  std::optional<spl::GameControlData> latest_;
  std::optional<spl::Endpoint> controller_;
  spl::DropCounters drops_;
  std::uint64_t accepted_ = 0;
  std::uint64_t returns_sent_ = 0;
};

}  // namespace naoloop::team_coordination
