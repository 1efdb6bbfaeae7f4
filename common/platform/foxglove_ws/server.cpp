#include "platform/foxglove_ws/server.h"

#include <algorithm>
#include <atomic>
#include <boost/asio.hpp>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "platform/foxglove_ws/session.h"

namespace naoloop::foxglove_ws {

namespace net = boost::asio;
using tcp = net::ip::tcp;

class Server::Impl final : public SessionHost {
 public:
  explicit Impl(ServerOptions options) : options_(std::move(options)), acceptor_(io_) {
    boost::system::error_code error;
    const auto address = net::ip::make_address(options_.bind_address, error);
    if (error) throw std::invalid_argument("--bind: '" + options_.bind_address + "' is not an IP address");
    const tcp::endpoint endpoint(address, options_.port);
    const std::string where = options_.bind_address + " port " + std::to_string(options_.port);
    acceptor_.open(endpoint.protocol(), error);
    if (!error) acceptor_.set_option(net::socket_base::reuse_address(true), error);
    if (!error) acceptor_.bind(endpoint, error);
    if (!error) acceptor_.listen(net::socket_base::max_listen_connections, error);
    if (error) throw std::runtime_error("cannot listen on " + where + ": " + error.message());
    port_ = acceptor_.local_endpoint().port();
    accept_next();
    thread_ = std::thread([this] { io_.run(); });
  }

  ~Impl() override { stop(); }

  void stop() {
    if (stopped_.exchange(true)) return;
    net::post(io_, [this] {
      boost::system::error_code ignored;
      acceptor_.close(ignored);
    });
    {
      std::lock_guard<std::mutex> lock(sessions_mutex_);
      for (const auto& session : sessions_) session->close();
    }
    io_.stop();
    if (thread_.joinable()) thread_.join();
    std::lock_guard<std::mutex> lock(sessions_mutex_);
    sessions_.clear();
  }

  std::uint16_t port() const { return port_; }

  std::uint32_t add_channel(ChannelSpec channel) {
    std::lock_guard<std::mutex> sessions_lock(sessions_mutex_);
    std::uint32_t id = 0;
    std::string advertise;
    {
      std::lock_guard<std::mutex> lock(channels_mutex_);
      id = next_channel_id_++;
      advertise = advertise_json({{id, channel}});
      channels_.emplace(id, std::move(channel));
    }
    for (const auto& session : sessions_) session->send_control(advertise);
    return id;
  }

  bool has_subscribers(std::uint32_t channel_id) const {
    std::lock_guard<std::mutex> lock(channels_mutex_);
    const auto it = subscribers_.find(channel_id);
    return it != subscribers_.end() && it->second > 0;
  }

  void publish(std::uint32_t channel_id, std::uint64_t log_time_ns, const Payload& payload) {
    if (!has_subscribers(channel_id)) return;
    std::lock_guard<std::mutex> lock(sessions_mutex_);
    for (const auto& session : sessions_) session->deliver(channel_id, log_time_ns, payload);
  }

  ServerStats stats() const {
    ServerStats s;
    s.clients_accepted = clients_accepted_;
    s.clients_refused = clients_refused_;
    s.malformed_messages = malformed_;
    s.refused_requests = refused_;
    std::lock_guard<std::mutex> lock(sessions_mutex_);
    s.clients_now = sessions_.size();
    s.dropped_messages = dropped_by_gone_clients_;
    for (const auto& session : sessions_) {
      s.dropped_messages += session->dropped();
      s.sent_messages += session->sent();
    }
    return s;
  }

  // SessionHost
  bool admit(const std::shared_ptr<Session>& session) override {
    std::lock_guard<std::mutex> sessions_lock(sessions_mutex_);
    if (sessions_.size() >= options_.max_clients) {
      ++clients_refused_;
      return false;
    }
    ++clients_accepted_;
    sessions_.push_back(session);
    session->send_control(server_info_json(options_.name));
    std::vector<std::pair<std::uint32_t, ChannelSpec>> all;
    {
      std::lock_guard<std::mutex> lock(channels_mutex_);
      all.assign(channels_.begin(), channels_.end());
    }
    if (!all.empty()) session->send_control(advertise_json(all));
    return true;
  }

  void remove(const Session& session) override {
    std::lock_guard<std::mutex> lock(sessions_mutex_);
    const auto it =
        std::find_if(sessions_.begin(), sessions_.end(), [&](const auto& s) { return s.get() == &session; });
    if (it == sessions_.end()) return;
    dropped_by_gone_clients_ += (*it)->dropped();
    sessions_.erase(it);
  }

  bool has_channel(std::uint32_t channel_id) const override {
    std::lock_guard<std::mutex> lock(channels_mutex_);
    return channels_.count(channel_id) > 0;
  }

  void count_subscriber(std::uint32_t channel_id, int change) override {
    std::lock_guard<std::mutex> lock(channels_mutex_);
    subscribers_[channel_id] += change;
  }
  void count_malformed() override { ++malformed_; }
  void count_refused() override { ++refused_; }
  std::size_t max_clients() const override { return options_.max_clients; }

 private:
  void accept_next() {
    acceptor_.async_accept([this](boost::system::error_code error, tcp::socket socket) {
      if (error) {
        if (error != net::error::operation_aborted && acceptor_.is_open()) accept_next();
        return;
      }
      std::make_shared<Session>(std::move(socket), *this, options_.queue, options_.max_client_message_bytes)
          ->start();
      accept_next();
    });
  }

  ServerOptions options_;
  net::io_context io_;
  tcp::acceptor acceptor_;
  std::thread thread_;
  std::uint16_t port_ = 0;
  std::atomic<bool> stopped_{false};

  mutable std::mutex sessions_mutex_;  // taken before channels_mutex_ when both are
  std::vector<std::shared_ptr<Session>> sessions_;
  std::uint64_t dropped_by_gone_clients_ = 0;

  mutable std::mutex channels_mutex_;
  std::map<std::uint32_t, ChannelSpec> channels_;
  std::map<std::uint32_t, int> subscribers_;
  std::uint32_t next_channel_id_ = 1;

  std::atomic<std::uint64_t> clients_accepted_{0}, clients_refused_{0}, malformed_{0}, refused_{0};
};

Server::Server(ServerOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
Server::~Server() = default;
std::uint16_t Server::port() const { return impl_->port(); }
std::uint32_t Server::add_channel(ChannelSpec channel) { return impl_->add_channel(std::move(channel)); }
bool Server::has_subscribers(std::uint32_t channel_id) const { return impl_->has_subscribers(channel_id); }
void Server::publish(std::uint32_t channel_id, std::uint64_t log_time_ns, const Payload& payload) {
  impl_->publish(channel_id, log_time_ns, payload);
}
ServerStats Server::stats() const { return impl_->stats(); }
void Server::stop() { impl_->stop(); }

}  // namespace naoloop::foxglove_ws
