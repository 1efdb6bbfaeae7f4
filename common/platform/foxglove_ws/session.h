// One client of the server: its WebSocket (Boost.Beast on one io thread), what it subscribed to,
// and its bounded queue (client_queue.h). Messages from other threads are queued under the
// session's lock and written by the io thread one at a time, so a publisher never waits for a
// client's socket.
//
// Handshake: an HTTP upgrade asking for the subprotocol foxglove.websocket.v1 (anything else is
// answered 400 and closed); then, if the host admits the client, serverInfo and the channels, else
// a status error naming the limit and a close (1013, try again later).
#pragma once

#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "platform/foxglove_ws/client_queue.h"
#include "platform/foxglove_ws/protocol.h"

namespace naoloop::foxglove_ws {

class Session;

// What a session needs from its server. Called on the io thread, never with the session's lock held.
class SessionHost {
 public:
  virtual ~SessionHost() = default;
  // Registers the session if the client limit allows; queues its serverInfo and advertise first.
  virtual bool admit(const std::shared_ptr<Session>& session) = 0;
  virtual void remove(const Session& session) = 0;
  virtual bool has_channel(std::uint32_t channel_id) const = 0;
  virtual void count_subscriber(std::uint32_t channel_id, int change) = 0;
  virtual void count_malformed() = 0;
  virtual void count_refused() = 0;
  virtual std::size_t max_clients() const = 0;
};

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(boost::asio::ip::tcp::socket socket, SessionHost& host, QueueLimits limits,
          std::size_t max_message_bytes);

  // Reads the handshake (io thread).
  void start();
  // Queues a message of `channel_id` if the client subscribed to it (any thread).
  void deliver(std::uint32_t channel_id, std::uint64_t log_time_ns, const Payload& payload);
  // Queues a JSON message (any thread); a client with too many waiting is closed.
  void send_control(std::string json);
  // Closes the socket (any thread).
  void close();

  std::uint64_t dropped() const;
  std::uint64_t sent() const;

 private:
  void on_request(boost::beast::error_code error, std::size_t);
  void reject_http(const std::string& reason);
  void on_accept(boost::beast::error_code error);
  void read_next();
  void on_read(boost::beast::error_code error, std::size_t);
  void handle_text(const std::string& text);
  void subscribe(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& subscriptions);
  void unsubscribe(const std::vector<std::uint32_t>& subscription_ids);
  void answer_error(const ProtocolError& error);
  void kick_locked();  // with mutex_ held: starts the write loop if it is idle
  void write_next();
  void on_write(boost::beast::error_code error, std::size_t);
  void finish();

  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
  SessionHost& host_;
  std::size_t max_message_bytes_;
  boost::beast::flat_buffer buffer_;
  boost::beast::http::request<boost::beast::http::string_body> request_;
  std::shared_ptr<boost::beast::http::response<boost::beast::http::string_body>> rejection_;
  Outgoing current_;  // the message being written (io thread)
  bool admitted_ = false;
  bool finished_ = false;

  mutable std::mutex mutex_;  // guards what follows
  ClientQueue queue_;
  bool open_ = false;     // handshake done, socket not closed
  bool writing_ = false;  // a write is in flight or posted
  bool closing_ = false;  // close once the queue is written
  std::map<std::uint32_t, std::uint32_t> channel_of_subscription_;
  std::map<std::uint32_t, std::uint32_t> subscription_of_channel_;
  std::uint64_t next_drop_report_ = 1;
  std::uint64_t sent_ = 0;
};

}  // namespace naoloop::foxglove_ws
