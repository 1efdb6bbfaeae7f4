// LoLA's transport: a Unix stream socket carrying one MessagePack map after another, with no
// other framing (a map ends where its last value ends).
//
// FrameStream reads whole maps (their raw bytes, for the codecs and for recordings) and writes
// encoded ones. connect_lola() is the robot side's client (naoloop-sensing --backend lola);
// LolaListener is what LoLA itself does, for the fake (naoloop fake-lola).
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "robot_io/lola/codec.h"

namespace naoloop::lola {

class FrameStream {
 public:
  explicit FrameStream(int fd);  // takes ownership
  ~FrameStream();
  FrameStream(const FrameStream&) = delete;
  FrameStream& operator=(const FrameStream&) = delete;

  // The next whole map's bytes; nullopt when none completed within `timeout`. Throws
  // std::runtime_error when the peer closed the socket, and FrameError when the bytes are not
  // MessagePack or a frame exceeds 64 KiB.
  std::optional<Bytes> read(std::chrono::milliseconds timeout);
  // Writes all of `bytes`; throws std::runtime_error when the peer is gone.
  void write(const Bytes& bytes);
  // True when a frame can be written now without waiting: the socket's send buffer is at most
  // half full (what poll's POLLOUT says of a Unix stream socket), i.e. the peer reads what it gets.
  bool has_room() const;

 private:
  int fd_;
  Bytes pending_;  // received bytes not yet returned as a frame
};

// Frames back to back (a recording: what --record-out writes, what --replay reads) split into one
// Bytes per map; FrameError names the frame that is not MessagePack or is cut short.
std::vector<Bytes> split_frames(const Bytes& bytes);

// Connects to LoLA's socket (default /tmp/robocup); throws std::runtime_error naming the path.
std::unique_ptr<FrameStream> connect_lola(const std::string& path);

class LolaListener {
 public:
  // Listens on `path` (an old socket file there is replaced); throws std::runtime_error.
  explicit LolaListener(const std::string& path);
  ~LolaListener();  // closes and removes the socket file
  LolaListener(const LolaListener&) = delete;
  LolaListener& operator=(const LolaListener&) = delete;

  // The next client, or nullptr when none connected within `timeout`.
  std::unique_ptr<FrameStream> accept(std::chrono::milliseconds timeout);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_;
};

}  // namespace naoloop::lola
