// The in-process team channel: the robots' encoded team messages (bytes, as on the wire) through the
// one channel model (channel_model.h: loss per receiver, delay, the message budget). A message sent
// in cycle k can first arrive in cycle k + 1 (a robot decides, then sends; its teammates hear it in
// their next cycle, as through the UDP relay), plus delay_cycles.
// Deterministic for a seed (the losses are drawn at send time, so the order of deliver() calls does
// not matter).
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "team/core/team_state.h"
#include "team/team_sim/channel_model.h"

namespace naoloop::team_sim {

struct Datagram {
  int sender = 0;
  std::uint64_t sent_cycle = 0;
  std::vector<std::uint8_t> bytes;
};

class LossyChannel {
 public:
  explicit LossyChannel(ChannelConfig config, int players = team::kMaxPlayers);

  // Broadcasts `bytes` from `player` in `cycle`; false (nothing sent) when the budget is spent.
  bool send(int player, const std::vector<std::uint8_t>& bytes, std::uint64_t cycle);
  // The datagrams that reach `player` at `cycle` (due at or before it, oldest first), removed.
  std::vector<Datagram> deliver(int player, std::uint64_t cycle);

  int sent() const { return model_.sent(); }
  int refused() const { return model_.refused(); }
  int lost() const { return model_.lost(); }
  int budget() const { return model_.budget(); }
  int budget_remaining() const { return model_.budget_remaining(); }
  long long bytes_sent() const { return bytes_sent_; }
  const ChannelConfig& config() const { return model_.config(); }

 private:
  struct Pending {
    std::uint64_t due_cycle;
    Datagram datagram;
  };
  ChannelModel model_;
  std::vector<std::deque<Pending>> queues_;  // per receiver [0..players]
  std::vector<Delivery> scratch_;
  long long bytes_sent_ = 0;
};

}  // namespace naoloop::team_sim
