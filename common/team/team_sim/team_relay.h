// The simulated team channel of `naoloop sim-team`: on one machine the robots cannot share a
// broadcast port, so every robot sends its team messages to this relay, which forwards each to every
// robot of the team (the SPL team message of spl/team_message.h or the claims message of
// claims/claims_message.h; the sender included: a robot hears its own broadcast) with the configured loss
// (independent per receiver; never for the sender itself) and delay, and counts the team's messages
// against the message budget as the GameController does.
//
// Loss, delay and budget are the one channel model (channel_model.h) the in-process team uses.
// Lockstep: messages collected in cycle k are delivered at the start of cycle k + 1 + delay_cycles
// (before that cycle's perception is published), so delay 0 is the next cycle. Losses are drawn in
// the order (cycle, sender, sequence, receiver), never in arrival order, so a seed gives one run.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "team/spl/drop_reason.h"
#include "team/spl/udp_socket.h"
#include "team/team_sim/channel_model.h"

namespace naoloop::team_sim {

struct TeamRelayConfig {
  int team = 1;
  double loss_rate = 0.0;  // 0..1 per receiver
  int delay_cycles = 0;
  int message_budget = 1200;
  std::uint64_t seed = 1;  // the channel model's (channel_seed() for a run's seed and loss)
};

class TeamRelay {
 public:
  explicit TeamRelay(const TeamRelayConfig& config);

  // The robots' team ports, index = player - 1.
  void set_robots(std::vector<spl::Endpoint> robots);
  // Takes the messages the robots sent during `cycle` and schedules their deliveries.
  void collect(std::uint64_t cycle);
  // Sends the deliveries due at `cycle`.
  void deliver(std::uint64_t cycle);

  spl::Endpoint local() const { return socket_.local(); }
  int accepted() const { return model_ ? model_->sent() : 0; }        // counted against the budget
  int over_budget() const { return model_ ? model_->refused() : 0; }  // beyond the budget (not forwarded)
  int lost() const { return model_ ? model_->lost() : 0; }            // receptions lost
  int forwarded() const { return forwarded_; }
  long long bytes_accepted() const { return bytes_accepted_; }  // of the messages counted against the budget
  int budget_remaining() const { return config_.message_budget - accepted(); }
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
  std::optional<ChannelModel> model_;  // made for the robots set
  std::deque<Pending> pending_;
  spl::DropCounters drops_;
  int forwarded_ = 0;
  long long bytes_accepted_ = 0;
};

}  // namespace naoloop::team_sim
