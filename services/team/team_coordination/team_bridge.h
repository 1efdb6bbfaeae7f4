// Carries the team's messages between robots over UDP: sends this robot's datagrams to the team
// destination (the team's broadcast address on a field; the simulator's relay on one machine) and
// hands the team port's datagrams to the robot's code (team_robot::TeamRobot), which validates each
// (size, header, version, team, player, ranges; stale sequence numbers); a refused one is counted
// here by reason.
#pragma once

#include <chrono>
#include <cstdint>
#include <vector>

#include "team/spl/drop_reason.h"
#include "team/spl/udp_socket.h"
#include "team/team_robot/team_robot.h"

namespace naoloop::team_coordination {

struct TeamBridgeConfig {
  spl::Endpoint bind{"0.0.0.0", 0};           // the team port to listen on
  spl::Endpoint destination{"127.0.0.1", 0};  // where this robot's messages go
  bool broadcast = false;                     // the destination is a broadcast address
};

class TeamBridge {
 public:
  explicit TeamBridge(const TeamBridgeConfig& config);

  // Hands the datagrams waiting now (waits up to `timeout` for the first) to `robot` at now_s.
  // Returns how many it took.
  int drain(team_robot::TeamRobot& robot, double now_s, std::chrono::milliseconds timeout);
  // Sends one datagram; false if the kernel refused it.
  bool send(const std::vector<std::uint8_t>& bytes);

  const spl::DropCounters& drops() const { return drops_; }
  std::uint64_t sent() const { return sent_; }
  std::uint64_t received() const { return received_; }
  spl::Endpoint local() const { return socket_.local(); }
  int fd() const { return socket_.fd(); }

 private:
  TeamBridgeConfig config_;
  spl::UdpSocket socket_;
  spl::DropCounters drops_;
  std::uint64_t sent_ = 0;
  std::uint64_t received_ = 0;
};

}  // namespace naoloop::team_coordination
