#include "platform/foxglove_ws/client_queue.h"

#include <utility>

namespace naoloop::foxglove_ws {

void ClientQueue::push_data(const std::array<std::uint8_t, kMessageDataHeaderBytes>& header,
                            Payload payload) {
  Outgoing item;
  item.header = header;
  item.payload = std::move(payload);
  const std::size_t bytes = item.bytes();
  while (!data_.empty() &&
         (data_.size() + 1 > limits_.max_data_messages || data_bytes_ + bytes > limits_.max_data_bytes)) {
    data_bytes_ -= data_.front().bytes();
    data_.pop_front();
    ++dropped_;
  }
  data_bytes_ += bytes;
  data_.push_back(std::move(item));
}

bool ClientQueue::push_control(std::string json) {
  if (control_.size() >= limits_.max_control_messages) return false;
  control_.push_back(std::move(json));
  return true;
}

bool ClientQueue::pop(Outgoing& out) {
  if (!control_.empty()) {
    out = Outgoing{};
    out.text = true;
    out.control = std::move(control_.front());
    control_.pop_front();
    return true;
  }
  if (data_.empty()) return false;
  out = std::move(data_.front());
  data_.pop_front();
  data_bytes_ -= out.bytes();
  return true;
}

}  // namespace naoloop::foxglove_ws
