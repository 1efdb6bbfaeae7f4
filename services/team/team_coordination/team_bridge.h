// Carries the team's states between robots as SPL team messages over UDP: sends this robot's
// message to the team destination (the team's broadcast address on a field; the simulator's relay
// on one machine) and receives the team port's messages, every one validated (team, player,
// ranges, size, header, version; stale sequence numbers) and counted by reason when refused.
#pragma once

#include <chrono>
#include <cstdint>

#include "team/spl/drop_reason.h"
#include "team/spl/team_message.h"
#include "team/spl/udp_socket.h"
#include "team/team_coordination/teammate_table.h"

namespace naoloop::team_coordination {

struct TeamBridgeConfig {
  int team = 1;
  int player = 1;
  int max_player = 5;
  spl::Endpoint bind{"0.0.0.0", 0};           // the team port to listen on
  spl::Endpoint destination{"127.0.0.1", 0};  // where this robot's messages go
  bool broadcast = false;                     // the destination is a broadcast address
};

class TeamBridge {
 public:
  explicit TeamBridge(const TeamBridgeConfig& config);

  // Takes the messages waiting now (waits up to `timeout` for the first) into `table` at now_s.
  // Returns how many were accepted.
  int drain(TeammateTable& table, double now_s, std::chrono::milliseconds timeout);
  // Sends `message` with this robot's next sequence number; false if the kernel refused it.
  bool send(spl::TeamMessage message);

  const spl::DropCounters& drops() const { return drops_; }
  std::uint64_t sent() const { return sent_; }
  std::uint64_t received() const { return received_; }
  std::uint16_t next_sequence() const { return sequence_; }
  spl::Endpoint local() const { return socket_.local(); }
  int fd() const { return socket_.fd(); }

 private:
  TeamBridgeConfig config_;
  spl::UdpSocket socket_;
  spl::DropCounters drops_;
  std::uint64_t sent_ = 0;
  std::uint64_t received_ = 0;
  std::uint16_t sequence_ = 0;
};

}  // namespace naoloop::team_coordination
