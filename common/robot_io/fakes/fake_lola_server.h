// The fake LoLA's socket side (`naoloop fake-lola`, tests): serves a FakeLolaRobot
// (fake_lola_robots.h) on a Unix socket as a NAO V6's LoLA does (lola_port.h), paced. No DDS.
//
// Every 12 ms, on absolute deadlines (CLOCK_MONOTONIC), it sends one sensor frame in the robot's
// exact layout (lola/codec.h) and waits for the answer until the next deadline; the answer is
// decoded, recorded (record_out: the bytes received, MessagePack maps back to back) and given to the
// robot, which then steps one cycle. A cycle whose answer did not arrive before the next deadline
// is missed (counted from the first answer on; the frames before it went to a client still
// starting); a client that disconnects is waited for again.
// stats_out (at exit): "robot" (robot_kind), "cycle_s", "cycles" (frames sent), "answered",
// "missed_cycles", "cycles_before_first_answer", "malformed_answers", "clients".
#pragma once

#include <cstdint>
#include <string>

#include "platform/util/stop_signal.h"
#include "robot_io/fakes/fake_lola_robots.h"
#include "robot_io/fakes/lola_port.h"

namespace naoloop::fakes {

struct FakeLolaServerConfig {
  std::string socket_path = "/tmp/robocup";
  std::string record_out;   // empty: answers not recorded
  std::string stats_out;    // empty: no stats file
  double duration_s = 0.0;  // wall time from the start; 0: until the stop signal
  std::string robot_kind;   // the stats' "robot" and the first line's name of the robot behind
};

// Opens the record file (util::InputError --record-out) and the socket, says "fake LoLA (kind)
// serving PATH" on stdout, and serves until `stop` or duration_s; then writes stats_out and a
// summary on stderr. Returns the counts.
FakeLolaCounts serve_fake_lola(const FakeLolaServerConfig& config, FakeLolaRobot& robot,
                               const util::StopSignal& stop);

}  // namespace naoloop::fakes
