// What the server still has to send one client, bounded so that a slow client costs a bounded
// amount of memory and never holds up anyone else:
// - data messages (binary message data frames) are bounded by count and bytes; when a new one
//   does not fit, the oldest are dropped and counted (a viewer wants the newest frames);
// - control messages (JSON: advertise, status, ...) are never dropped, as a client that missed one
//   would misread what follows; they are bounded by count, and a client that lets that many pile
//   up is to be closed.
// Control messages go out before data. Not thread-safe: the owner locks.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "platform/foxglove_ws/protocol.h"

namespace naoloop::foxglove_ws {

using Payload = std::shared_ptr<const std::vector<std::uint8_t>>;

struct Outgoing {
  bool text = false;
  std::string control;                                         // text: the JSON
  std::array<std::uint8_t, kMessageDataHeaderBytes> header{};  // binary: the frame's header
  Payload payload;                                             // binary: the message, shared by clients
  std::size_t bytes() const {
    return text ? control.size() : header.size() + (payload ? payload->size() : 0);
  }
};

struct QueueLimits {
  std::size_t max_data_messages = 512;
  std::size_t max_data_bytes = 32u << 20;
  std::size_t max_control_messages = 4096;
};

class ClientQueue {
 public:
  explicit ClientQueue(QueueLimits limits = {}) : limits_(limits) {}

  // Queues a data message, dropping the oldest ones while it does not fit. A message larger than
  // max_data_bytes on its own is queued alone.
  void push_data(const std::array<std::uint8_t, kMessageDataHeaderBytes>& header, Payload payload);
  // Queues a control message; false (and nothing queued) if max_control_messages wait already.
  bool push_control(std::string json);
  // The next message to send, control first; false if none waits.
  bool pop(Outgoing& out);

  bool empty() const { return control_.empty() && data_.empty(); }
  std::size_t data_messages() const { return data_.size(); }
  std::size_t data_bytes() const { return data_bytes_; }
  std::uint64_t dropped() const { return dropped_; }

 private:
  QueueLimits limits_;
  std::deque<std::string> control_;
  std::deque<Outgoing> data_;
  std::size_t data_bytes_ = 0;
  std::uint64_t dropped_ = 0;
};

}  // namespace naoloop::foxglove_ws
