// A Foxglove WebSocket client for the view benchmark (Boost.Beast, blocking, on a thread of its
// own): subscribes to the named topics as they are advertised and, for each message, takes the
// latency the view added: the time it arrives here minus the log time in its header, which is
// when the view's DDS reader received the sample (both CLOCK_REALTIME, one machine). A client made
// with `reads = false` subscribes, then never reads again.
#pragma once

#include <sys/socket.h>

#include <atomic>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace naoloop::bench {

inline std::uint64_t realtime_ns() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

class BenchClient {
 public:
  BenchClient(std::uint16_t port, std::set<std::string> topics, bool reads = true)
      : topics_(std::move(topics)), reads_(reads), ws_(io_) {
    namespace beast = boost::beast;
    ws_.next_layer().connect({boost::asio::ip::make_address("127.0.0.1"), port});
    ws_.set_option(beast::websocket::stream_base::decorator([](beast::websocket::request_type& request) {
      request.set(beast::http::field::sec_websocket_protocol, "foxglove.websocket.v1");
    }));
    ws_.handshake("127.0.0.1", "/");
    thread_ = std::thread([this] { run(); });
  }
  ~BenchClient() {
    stop_ = true;
    ::shutdown(ws_.next_layer().native_handle(), SHUT_RDWR);  // ends a blocked read
    thread_.join();
  }

  // Latencies (ns) of the messages on `topic` so far, and how many arrived.
  std::vector<std::int64_t> latencies_ns(const std::string& topic) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = latencies_.find(topic);
    return it == latencies_.end() ? std::vector<std::int64_t>{} : it->second;
  }
  // Every topic advertised to this client so far.
  std::set<std::string> advertised() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return advertised_;
  }
  std::size_t subscribed() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return topic_of_subscription_.size();
  }

 private:
  void run() {
    try {
      boost::beast::flat_buffer buffer;
      while (!stop_) {
        ws_.read(buffer);
        const auto data = buffer.data();
        if (ws_.got_text()) {
          on_text(boost::beast::buffers_to_string(data));
        } else {
          on_binary(static_cast<const std::uint8_t*>(data.data()), data.size());
        }
        buffer.consume(buffer.size());
        if (!reads_ && subscribed() == topics_.size()) {
          while (!stop_) std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
      }
    } catch (const std::exception&) {
      // the socket was shut down
    }
  }

  void on_text(const std::string& text) {
    const auto message = nlohmann::json::parse(text, nullptr, false);
    if (message.is_discarded() || message.value("op", "") != "advertise") return;
    for (const auto& channel : message["channels"]) {
      const std::string topic = channel["topic"];
      {
        std::lock_guard<std::mutex> lock(mutex_);
        advertised_.insert(topic);
      }
      if (topics_.count(topic) == 0) continue;
      const std::uint32_t id = channel["id"];
      {
        std::lock_guard<std::mutex> lock(mutex_);
        topic_of_subscription_[id] = topic;
      }
      ws_.text(true);
      ws_.write(boost::asio::buffer(
          nlohmann::json{{"op", "subscribe"}, {"subscriptions", {{{"id", id}, {"channelId", id}}}}}.dump()));
    }
  }

  void on_binary(const std::uint8_t* data, std::size_t size) {
    const std::uint64_t now_ns = realtime_ns();
    if (size < 13 || data[0] != 0x01) return;
    std::uint32_t subscription = 0;
    std::uint64_t log_time_ns = 0;
    for (int i = 0; i < 4; ++i) subscription |= std::uint32_t{data[1 + i]} << (8 * i);
    for (int i = 0; i < 8; ++i) log_time_ns |= std::uint64_t{data[5 + i]} << (8 * i);
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = topic_of_subscription_.find(subscription);
    if (it == topic_of_subscription_.end()) return;
    latencies_[it->second].push_back(static_cast<std::int64_t>(now_ns) -
                                     static_cast<std::int64_t>(log_time_ns));
  }

  std::set<std::string> topics_;
  bool reads_;
  boost::asio::io_context io_;
  boost::beast::websocket::stream<boost::asio::ip::tcp::socket> ws_;
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;
  std::map<std::uint32_t, std::string> topic_of_subscription_;
  std::set<std::string> advertised_;
  std::map<std::string, std::vector<std::int64_t>> latencies_;
  std::thread thread_;
};

}  // namespace naoloop::bench
