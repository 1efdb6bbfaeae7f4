#include "platform/foxglove_ws/session.h"

#include <boost/asio/post.hpp>
#include <chrono>

namespace naoloop::foxglove_ws {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;

constexpr auto kHandshakeTimeout = std::chrono::seconds(10);

// True if the comma-separated Sec-WebSocket-Protocol list names `wanted`.
bool offers_subprotocol(beast::string_view offered, beast::string_view wanted) {
  while (!offered.empty()) {
    const auto comma = offered.find(',');
    beast::string_view item = offered.substr(0, comma);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    if (item == wanted) return true;
    if (comma == beast::string_view::npos) break;
    offered.remove_prefix(comma + 1);
  }
  return false;
}

}  // namespace

Session::Session(net::ip::tcp::socket socket, SessionHost& host, QueueLimits limits,
                 std::size_t max_message_bytes)
    : ws_(std::move(socket)), host_(host), max_message_bytes_(max_message_bytes), queue_(limits) {}

void Session::start() {
  beast::error_code ignored;
  beast::get_lowest_layer(ws_).socket().set_option(net::ip::tcp::no_delay(true), ignored);
  beast::get_lowest_layer(ws_).expires_after(kHandshakeTimeout);
  http::async_read(ws_.next_layer(), buffer_, request_,
                   beast::bind_front_handler(&Session::on_request, shared_from_this()));
}

void Session::on_request(beast::error_code error, std::size_t) {
  if (error) return;
  if (!websocket::is_upgrade(request_)) return reject_http("a WebSocket upgrade is expected");
  if (!offers_subprotocol(request_[http::field::sec_websocket_protocol], kSubprotocol)) {
    return reject_http(std::string("the subprotocol ") + kSubprotocol + " is expected");
  }
  beast::get_lowest_layer(ws_).expires_never();
  websocket::stream_base::timeout timeout{};
  timeout.handshake_timeout = kHandshakeTimeout;
  timeout.idle_timeout = websocket::stream_base::none();
  timeout.keep_alive_pings = false;
  ws_.set_option(timeout);
  ws_.set_option(websocket::stream_base::decorator([](websocket::response_type& response) {
    response.set(http::field::sec_websocket_protocol, kSubprotocol);
    response.set(http::field::server, "naoloop view");
  }));
  ws_.read_message_max(max_message_bytes_);
  // One frame per message: fragmenting an image into write-buffer-sized frames costs a write each.
  ws_.auto_fragment(false);
  ws_.async_accept(request_, beast::bind_front_handler(&Session::on_accept, shared_from_this()));
}

void Session::reject_http(const std::string& reason) {
  rejection_ =
      std::make_shared<http::response<http::string_body>>(http::status::bad_request, request_.version());
  rejection_->set(http::field::content_type, "text/plain");
  rejection_->body() = "naoloop view speaks the Foxglove WebSocket protocol: " + reason + "\n";
  rejection_->keep_alive(false);
  rejection_->prepare_payload();
  http::async_write(
      ws_.next_layer(), *rejection_, [self = shared_from_this()](beast::error_code, std::size_t) {
        beast::error_code ignored;
        beast::get_lowest_layer(self->ws_).socket().shutdown(net::ip::tcp::socket::shutdown_send, ignored);
      });
}

void Session::on_accept(beast::error_code error) {
  if (error) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    open_ = true;
  }
  admitted_ = host_.admit(shared_from_this());
  if (!admitted_) {
    host_.count_refused();
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_control(status_json(StatusLevel::kError, "too many clients: this server takes at most " +
                                                             std::to_string(host_.max_clients())));
    closing_ = true;
    kick_locked();
    return;
  }
  read_next();
}

void Session::read_next() {
  ws_.async_read(buffer_, beast::bind_front_handler(&Session::on_read, shared_from_this()));
}

void Session::on_read(beast::error_code error, std::size_t) {
  if (error) return finish();
  if (ws_.got_text()) {
    handle_text(beast::buffers_to_string(buffer_.data()));
  } else {
    const auto data = buffer_.data();
    answer_error(refuse_client_binary(static_cast<const std::uint8_t*>(data.data()), data.size()));
  }
  buffer_.consume(buffer_.size());
  read_next();
}

void Session::handle_text(const std::string& text) {
  try {
    const ClientRequest request = parse_client_text(text);
    if (request.kind == ClientRequest::Kind::kSubscribe) subscribe(request.subscriptions);
    if (request.kind == ClientRequest::Kind::kUnsubscribe) unsubscribe(request.subscription_ids);
  } catch (const ProtocolError& e) {
    answer_error(e);
  }
}

void Session::subscribe(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& subscriptions) {
  for (const auto& [subscription, channel] : subscriptions) {
    if (!host_.has_channel(channel)) {
      answer_error({ProtocolError::Kind::kMalformed, "subscribe: no channel " + std::to_string(channel)});
      continue;
    }
    bool added = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (channel_of_subscription_.count(subscription) == 0 && subscription_of_channel_.count(channel) == 0) {
        channel_of_subscription_[subscription] = channel;
        subscription_of_channel_[channel] = subscription;
        added = true;
      }
    }
    if (added) {
      host_.count_subscriber(channel, +1);
    } else {
      answer_error({ProtocolError::Kind::kMalformed, "subscribe: subscription " +
                                                         std::to_string(subscription) + " or channel " +
                                                         std::to_string(channel) + " is already subscribed"});
    }
  }
}

void Session::unsubscribe(const std::vector<std::uint32_t>& subscription_ids) {
  for (const std::uint32_t subscription : subscription_ids) {
    std::uint32_t channel = 0;
    bool removed = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto it = channel_of_subscription_.find(subscription);
      if (it != channel_of_subscription_.end()) {
        channel = it->second;
        subscription_of_channel_.erase(channel);
        channel_of_subscription_.erase(it);
        removed = true;
      }
    }
    if (removed) {
      host_.count_subscriber(channel, -1);
    } else {
      answer_error(
          {ProtocolError::Kind::kMalformed, "unsubscribe: no subscription " + std::to_string(subscription)});
    }
  }
}

void Session::answer_error(const ProtocolError& error) {
  if (error.kind() == ProtocolError::Kind::kMalformed) host_.count_malformed();
  if (error.kind() == ProtocolError::Kind::kRefused) host_.count_refused();
  send_control(status_json(StatusLevel::kError, error.what()));
}

void Session::deliver(std::uint32_t channel_id, std::uint64_t log_time_ns, const Payload& payload) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!open_ || closing_) return;
  const auto it = subscription_of_channel_.find(channel_id);
  if (it == subscription_of_channel_.end()) return;
  queue_.push_data(message_data_header(it->second, log_time_ns), payload);
  if (queue_.dropped() >= next_drop_report_) {
    // The first loss, then every 1000th: the client learns that it is too slow, and how much.
    queue_.push_control(status_json(StatusLevel::kWarning, "this connection is slower than the data: " +
                                                               std::to_string(queue_.dropped()) +
                                                               " messages dropped so far, oldest first"));
    next_drop_report_ = (queue_.dropped() / 1000 + 1) * 1000;
  }
  kick_locked();
}

void Session::send_control(std::string json) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!open_) return;
  if (!queue_.push_control(std::move(json))) {
    // A client that lets thousands of control messages pile up is not reading: close it.
    open_ = false;
    net::post(ws_.get_executor(), [self = shared_from_this()] {
      beast::error_code ignored;
      beast::get_lowest_layer(self->ws_).socket().close(ignored);
    });
    return;
  }
  kick_locked();
}

void Session::kick_locked() {
  if (writing_ || !open_) return;
  writing_ = true;
  net::post(ws_.get_executor(), [self = shared_from_this()] { self->write_next(); });
}

void Session::write_next() {
  bool have = false;
  bool close_now = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    have = open_ && queue_.pop(current_);
    if (!have) {
      writing_ = false;
      close_now = open_ && closing_;
    }
  }
  if (close_now) {
    ws_.async_close(websocket::close_code::try_again_later,
                    [self = shared_from_this()](beast::error_code) {});
    return;
  }
  if (!have) return;
  ws_.text(current_.text);
  if (current_.text) {
    ws_.async_write(net::buffer(current_.control),
                    beast::bind_front_handler(&Session::on_write, shared_from_this()));
  } else {
    const std::array<net::const_buffer, 2> buffers{net::buffer(current_.header),
                                                   net::buffer(*current_.payload)};
    ws_.async_write(buffers, beast::bind_front_handler(&Session::on_write, shared_from_this()));
  }
}

void Session::on_write(beast::error_code error, std::size_t) {
  current_ = Outgoing{};
  if (error) {
    std::lock_guard<std::mutex> lock(mutex_);
    writing_ = false;
    open_ = false;
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++sent_;
  }
  write_next();
}

void Session::finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    open_ = false;
  }
  if (finished_ || !admitted_) return;
  finished_ = true;
  std::vector<std::uint32_t> channels;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [channel, subscription] : subscription_of_channel_) channels.push_back(channel);
    subscription_of_channel_.clear();
    channel_of_subscription_.clear();
  }
  for (const std::uint32_t channel : channels) host_.count_subscriber(channel, -1);
  host_.remove(*this);
}

void Session::close() {
  net::post(ws_.get_executor(), [self = shared_from_this()] {
    beast::error_code ignored;
    beast::get_lowest_layer(self->ws_).socket().close(ignored);
  });
}

std::uint64_t Session::dropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return queue_.dropped();
}

std::uint64_t Session::sent() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sent_;
}

}  // namespace naoloop::foxglove_ws
