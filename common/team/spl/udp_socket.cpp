#include "team/spl/udp_socket.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace naoloop::spl {
namespace {

sockaddr_in to_sockaddr(const Endpoint& e) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(e.port);
  if (::inet_pton(AF_INET, e.address.c_str(), &a.sin_addr) != 1)
    throw std::runtime_error("not an IPv4 address: " + e.address);
  return a;
}

Endpoint from_sockaddr(const sockaddr_in& a) {
  char text[INET_ADDRSTRLEN] = {};
  ::inet_ntop(AF_INET, &a.sin_addr, text, sizeof(text));
  return Endpoint{text, ntohs(a.sin_port)};
}

}  // namespace

UdpSocket::UdpSocket(const Endpoint& local, bool broadcast, bool reuse) {
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("cannot create a UDP socket: ") + std::strerror(errno));
  const int one = 1;
  if (broadcast) ::setsockopt(fd_, SOL_SOCKET, SO_BROADCAST, &one, sizeof(one));
  if (reuse) ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  const sockaddr_in addr = to_sockaddr(local);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error("cannot bind UDP " + local.to_string() + ": " + why);
  }
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

bool UdpSocket::send_to(const Endpoint& destination, const std::vector<std::uint8_t>& bytes) {
  const sockaddr_in addr = to_sockaddr(destination);
  const ssize_t n =
      ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr));
  return n == static_cast<ssize_t>(bytes.size());
}

std::optional<Datagram> UdpSocket::receive(std::chrono::milliseconds timeout) {
  pollfd p{fd_, POLLIN, 0};
  const int ready = ::poll(&p, 1, static_cast<int>(timeout.count()));
  if (ready <= 0 || (p.revents & POLLIN) == 0) return std::nullopt;
  Datagram d;
  d.bytes.resize(kMaxDatagram);
  sockaddr_in from{};
  socklen_t from_len = sizeof(from);
  // MSG_TRUNC: the return value is the datagram's real length even when it did not fit.
  const ssize_t n = ::recvfrom(fd_, d.bytes.data(), d.bytes.size(), MSG_TRUNC,
                               reinterpret_cast<sockaddr*>(&from), &from_len);
  if (n < 0) return std::nullopt;
  d.truncated = static_cast<std::size_t>(n) > kMaxDatagram;
  d.bytes.resize(d.truncated ? kMaxDatagram : static_cast<std::size_t>(n));
  d.sender = from_sockaddr(from);
  return d;
}

Endpoint UdpSocket::local() const {
  sockaddr_in a{};
  socklen_t len = sizeof(a);
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  return from_sockaddr(a);
}

}  // namespace naoloop::spl
