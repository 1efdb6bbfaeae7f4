// A UDP socket bound to an address and port, sending datagrams to any endpoint and receiving with
// a timeout. Datagrams longer than kMaxDatagram are reported with `truncated` so the caller
// counts them as over-size instead of parsing a cut copy.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

#include "team/spl/endpoint.h"

namespace naoloop::spl {

struct Datagram {
  std::vector<std::uint8_t> bytes;
  Endpoint sender;
  bool truncated = false;  // longer than kMaxDatagram; bytes holds the first kMaxDatagram
};

class UdpSocket {
 public:
  static constexpr std::size_t kMaxDatagram = 2048;

  // Binds to `local` (port 0: any free port). `broadcast` allows sending to broadcast addresses;
  // `reuse` lets several sockets bind the same port (SO_REUSEADDR, for a shared broadcast port).
  // Throws std::runtime_error naming the address if it cannot bind.
  explicit UdpSocket(const Endpoint& local, bool broadcast = false, bool reuse = false);
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  // Sends one datagram; false if the kernel refused it.
  bool send_to(const Endpoint& destination, const std::vector<std::uint8_t>& bytes);
  // The next datagram, or nullopt after `timeout` (or when interrupted).
  std::optional<Datagram> receive(std::chrono::milliseconds timeout);

  // The bound address (the real port when bound to port 0).
  Endpoint local() const;
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

}  // namespace naoloop::spl
