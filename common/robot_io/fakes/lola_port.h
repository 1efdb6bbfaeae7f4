// One LoLA socket's server side, as a NAO V6's LoLA serves it: the listener, the one client it
// serves, the answers decoded, recorded and counted. No DDS, no clock of its own: the caller paces
// the cycles (serve_fake_lola at 12 ms on absolute deadlines; the match world in lockstep,
// common/motion/match_world/world_lola_server.h).
//
// Per cycle: send() the sensor frame (a cycle counted), then answer() waits for the client's answer
// until a timeout; the newest answer received is the cycle's (an answer that came too late for its
// cycle is still queued: every one is recorded, the newest used). A cycle without an answer is
// missed, counted from the client's first answer on (before it, the client is still starting). A
// client that disconnects or sends bytes that are not MessagePack is dropped (said on stderr) and
// another is waited for.
#pragma once

#include <chrono>
#include <cstdint>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "robot_io/lola/codec.h"
#include "robot_io/lola/frame_stream.h"
#include "robot_io/lola/frames.h"

namespace naoloop::fakes {

struct FakeLolaCounts {
  std::uint64_t cycles = 0;  // frames sent
  std::uint64_t answered = 0;
  std::uint64_t missed = 0;               // no answer before the timeout, after the first answer
  std::uint64_t before_first_answer = 0;  // frames sent before the client's first answer
  std::uint64_t malformed = 0;
  std::uint64_t clients = 0;
  // Frames not sent because the client had not read the ones before (its socket's buffer half
  // full): LoLA goes on at its rate whatever a client does, and one client that stops reading must
  // not hold up the others' frames. After its first answer (a missed cycle) and before it (a
  // client still starting, as before_first_answer).
  std::uint64_t skipped = 0;
  std::uint64_t skipped_before_first_answer = 0;
};

class LolaPort {
 public:
  // Listens on socket_path (std::runtime_error); record_out: the answers' bytes are appended there
  // (util::InputError "--record-out" when it cannot be written; empty: not recorded). log_name
  // starts its lines on stderr ("naoloop fake-lola").
  LolaPort(const std::string& socket_path, const std::string& record_out, std::string log_name);
  ~LolaPort();

  bool connected() const { return client_ != nullptr; }
  // Takes a waiting client within `timeout` when none is served; true when one is served.
  bool accept(std::chrono::milliseconds timeout);
  // One cycle's frame; false when there is no client or it is gone (then dropped), or when the
  // client has not read the frames before (counted in skipped).
  bool send(const lola::SensorFrame& frame);
  // The cycle's answer (see above); nullopt when none came in time, it was malformed, or the client
  // went away (then connected() is false).
  std::optional<lola::ActuatorFrame> answer(std::chrono::milliseconds timeout);

  const FakeLolaCounts& counts() const { return counts_; }
  const std::string& socket_path() const { return listener_.path(); }
  void flush();

 private:
  std::optional<lola::Bytes> newest_answer(std::chrono::milliseconds timeout);
  void record(const lola::Bytes& answer);
  void drop(const std::string& why, const char* then);

  std::string log_name_;
  std::ofstream record_;
  lola::LolaListener listener_;  // last of the socket's parts: a client that connects is served at once
  std::unique_ptr<lola::FrameStream> client_;
  FakeLolaCounts counts_;
};

}  // namespace naoloop::fakes
