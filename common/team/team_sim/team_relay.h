// The simulated team channel of `naoloop sim-team`: on one machine the robots cannot share a
// broadcast port, so every robot sends its team messages to this relay, which forwards each to every
// robot of the team (the sender included: a robot hears its own broadcast) with the configured loss
// (independent per receiver; never for the sender itself) and delay, and counts the team's messages
// against the message budget as the GameController does.
//
// Lockstep: messages collected in cycle k are delivered at the start of cycle k + 1 + delay_cycles
// (before that cycle's perception is published), so delay 0 is the next cycle. Losses are drawn in
// the order (cycle, sender, sequence, receiver), never in arrival order, so a seed gives one run.
#pragma once

#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include "team/spl/drop_reason.h"
#include "team/spl/udp_socket.h"

namespace naoloop::team_sim {

struct TeamRelayConfig {
  int team = 1;
  double loss_rate = 0.0;  // 0..1 per receiver
  int delay_cycles = 0;
  int message_budget = 1200;
  std::uint64_t seed = 1;
};

class TeamRelay {
 public:
  explicit TeamRelay(const TeamRelayConfig& config);

  // The robots' team ports, index = player - 1.
  void set_robots(std::vector<spl::Endpoint> robots) { robots_ = std::move(robots); }
  // Takes the messages the robots sent during `cycle` and schedules their deliveries.
  void collect(std::uint64_t cycle);
  // Sends the deliveries due at `cycle`.
  void deliver(std::uint64_t cycle);

  spl::Endpoint local() const { return socket_.local(); }
  int accepted() const { return accepted_; }        // team messages counted against the budget
  int over_budget() const { return over_budget_; }  // messages beyond the budget (not forwarded)
  int lost() const { return lost_; }                // receptions lost
  int forwarded() const { return forwarded_; }
  int budget_remaining() const { return config_.message_budget - accepted_; }
  const spl::DropCounters& drops() const { return drops_; }

 private:
  struct Pending {
    std::uint64_t due_cycle;
    int receiver;  // player
    std::vector<std::uint8_t> bytes;
  };
  TeamRelayConfig config_;
  spl::UdpSocket socket_;
  std::vector<spl::Endpoint> robots_;
  std::mt19937_64 rng_;
  std::deque<Pending> pending_;
  spl::DropCounters drops_;
  int accepted_ = 0, over_budget_ = 0, lost_ = 0, forwarded_ = 0;
};

}  // namespace naoloop::team_sim
