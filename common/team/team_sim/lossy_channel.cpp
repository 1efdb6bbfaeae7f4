#include "team/team_sim/lossy_channel.h"

namespace naoloop::team_sim {

LossyChannel::LossyChannel(ChannelConfig config, int players)
    : model_(config, players), queues_(static_cast<std::size_t>(players) + 1) {}

bool LossyChannel::send(int player, const std::vector<std::uint8_t>& bytes, std::uint64_t cycle) {
  if (player < 1) return model_.admit(-1, cycle, &scratch_);  // throws: no such player
  if (!model_.admit(player, cycle + 1, &scratch_)) return false;
  bytes_sent_ += static_cast<long long>(bytes.size());
  for (const Delivery& d : scratch_)
    queues_[static_cast<std::size_t>(d.receiver)].push_back({d.due_cycle, {player, cycle, bytes}});
  return true;
}

std::vector<Datagram> LossyChannel::deliver(int player, std::uint64_t cycle) {
  std::vector<Datagram> out;
  if (player < 1 || player >= static_cast<int>(queues_.size())) return out;
  auto& queue = queues_[static_cast<std::size_t>(player)];
  while (!queue.empty() && queue.front().due_cycle <= cycle) {
    out.push_back(std::move(queue.front().datagram));
    queue.pop_front();
  }
  return out;
}

}  // namespace naoloop::team_sim
