#include "robot_io/lola/frame_stream.h"

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <msgpack.hpp>
#include <stdexcept>

namespace naoloop::lola {
namespace {

constexpr std::size_t kMaxFrameBytes = 64 * 1024;

sockaddr_un address_of(const std::string& path) {
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  if (path.empty() || path.size() >= sizeof(address.sun_path)) {
    throw std::runtime_error("LoLA socket path '" + path + "' is empty or too long");
  }
  std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
  return address;
}

std::string error_text() { return std::strerror(errno); }

// msgpack-c's parser without building objects; remembers a parse error (the null visitor ignores it).
struct ErrorCheckingVisitor : msgpack::null_visitor {
  bool error = false;
  void parse_error(std::size_t, std::size_t) { error = true; }
};

// The length of the first whole MessagePack object in `bytes`, or 0 when it is not complete yet.
std::size_t first_object_size(const Bytes& bytes) {
  if (bytes.empty()) return 0;
  ErrorCheckingVisitor visitor;
  std::size_t offset = 0;
  if (msgpack::parse(reinterpret_cast<const char*>(bytes.data()), bytes.size(), offset, visitor))
    return offset;
  if (visitor.error) throw FrameError("", "the bytes received are not MessagePack");
  return 0;
}

}  // namespace

FrameStream::FrameStream(int fd) : fd_(fd) {}

FrameStream::~FrameStream() {
  if (fd_ >= 0) ::close(fd_);
}

std::optional<Bytes> FrameStream::read(std::chrono::milliseconds timeout) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + timeout;
  while (true) {
    if (const std::size_t size = first_object_size(pending_); size > 0) {
      Bytes frame(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(size));
      pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(size));
      return frame;
    }
    if (pending_.size() > kMaxFrameBytes) throw FrameError("", "a frame longer than 64 KiB");
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::max<std::int64_t>(0, left.count())));
    if (ready < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("LoLA socket: poll: " + error_text());
    }
    if (ready == 0) return std::nullopt;
    std::uint8_t chunk[4096];
    const ssize_t n = ::recv(fd_, chunk, sizeof(chunk), 0);
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      throw std::runtime_error("LoLA socket: recv: " + error_text());
    }
    if (n == 0) throw std::runtime_error("LoLA socket closed by the peer");
    pending_.insert(pending_.end(), chunk, chunk + n);
  }
}

void FrameStream::write(const Bytes& bytes) {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("LoLA socket: send: " + error_text());
    }
    sent += static_cast<std::size_t>(n);
  }
}

bool FrameStream::has_room() const {
  pollfd p{fd_, POLLOUT, 0};
  return ::poll(&p, 1, 0) > 0 && (p.revents & POLLOUT) != 0;
}

std::vector<Bytes> split_frames(const Bytes& bytes) {
  std::vector<Bytes> frames;
  std::size_t offset = 0;
  while (offset < bytes.size()) {
    const Bytes rest(bytes.begin() + static_cast<std::ptrdiff_t>(offset), bytes.end());
    std::size_t size = 0;
    try {
      size = first_object_size(rest);
    } catch (const FrameError&) {
      throw FrameError("", "frame " + std::to_string(frames.size()) + " is not MessagePack");
    }
    if (size == 0) throw FrameError("", "frame " + std::to_string(frames.size()) + " is cut short");
    frames.emplace_back(rest.begin(), rest.begin() + static_cast<std::ptrdiff_t>(size));
    offset += size;
  }
  return frames;
}

std::unique_ptr<FrameStream> connect_lola(const std::string& path) {
  const sockaddr_un address = address_of(path);
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw std::runtime_error("LoLA socket: " + error_text());
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0) {
    const std::string why = error_text();
    ::close(fd);
    throw std::runtime_error("cannot connect to LoLA at " + path + ": " + why);
  }
  return std::make_unique<FrameStream>(fd);
}

LolaListener::LolaListener(const std::string& path) : path_(path), fd_(-1) {
  const sockaddr_un address = address_of(path);
  fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error("LoLA socket: " + error_text());
  ::unlink(path.c_str());
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0 ||
      ::listen(fd_, 1) != 0) {
    const std::string why = error_text();
    ::close(fd_);
    throw std::runtime_error("cannot serve LoLA at " + path + ": " + why);
  }
}

LolaListener::~LolaListener() {
  ::close(fd_);
  ::unlink(path_.c_str());
}

std::unique_ptr<FrameStream> LolaListener::accept(std::chrono::milliseconds timeout) {
  pollfd p{fd_, POLLIN, 0};
  const int ready = ::poll(&p, 1, static_cast<int>(timeout.count()));
  if (ready <= 0) return nullptr;
  const int client = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
  if (client < 0) return nullptr;
  return std::make_unique<FrameStream>(client);
}

}  // namespace naoloop::lola
