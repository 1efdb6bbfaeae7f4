// A read-only Foxglove WebSocket server: it advertises channels, streams their messages to the
// clients that subscribed, and refuses everything else with a status message.
//
// Safe by default: it binds the loopback address unless told another; it takes at most
// `max_clients` clients (one more is told so and closed); each client has a bounded queue that
// drops its oldest data messages when the client is slow (client_queue.h), so publish() never
// waits for a client; every malformed or refused client message is answered with a status
// message (op "status", level error) and counted.
//
// One io thread runs every socket. add_channel(), publish(), has_subscribers() and stats() may be
// called from any thread.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "platform/foxglove_ws/client_queue.h"
#include "platform/foxglove_ws/protocol.h"

namespace naoloop::foxglove_ws {

struct ServerOptions {
  std::string bind_address = "127.0.0.1";
  std::uint16_t port = 8765;  // 0: the kernel picks one (port() tells which)
  std::size_t max_clients = 8;
  QueueLimits queue;
  std::size_t max_client_message_bytes = 64u << 10;  // a larger client message closes its connection
  std::string name = "naoloop view";
};

struct ServerStats {
  std::uint64_t clients_now = 0;
  std::uint64_t clients_accepted = 0;
  std::uint64_t clients_refused = 0;     // over the client limit
  std::uint64_t malformed_messages = 0;  // not JSON, unknown op, bad fields, unknown channel, ...
  std::uint64_t refused_requests = 0;    // publishing, parameters, services (and clients over the limit)
  std::uint64_t dropped_messages = 0;    // data messages slow clients lost, clients gone included
  std::uint64_t sent_messages = 0;       // of the clients connected now
};

class Server {
 public:
  // Binds and starts listening. Throws std::invalid_argument for an address that is not an IP
  // address, std::runtime_error naming the address and port if it cannot listen there.
  explicit Server(ServerOptions options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  std::uint16_t port() const;
  // Adds a channel and advertises it to every client; returns its id.
  std::uint32_t add_channel(ChannelSpec channel);
  bool has_subscribers(std::uint32_t channel_id) const;
  // Queues the message for every client subscribed to the channel; never blocks on a client.
  void publish(std::uint32_t channel_id, std::uint64_t log_time_ns, const Payload& payload);
  ServerStats stats() const;
  // Closes every connection and stops the io thread (the destructor does it too).
  void stop();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace naoloop::foxglove_ws
