// `naoloop fake-lola`: serves LoLA's socket as a NAO V6 does, for tests and for users without a robot.
//
// Every 12 ms, on absolute deadlines (CLOCK_MONOTONIC), it sends one sensor frame in the robot's
// exact layout (lola/codec.h) and waits for the answer until the next deadline; the answer is
// decoded, recorded (record_out: the bytes received, MessagePack maps back to back) and given to the
// robot behind it (fake_lola_robots.h), which then steps one cycle. A cycle whose answer did not
// arrive before the next deadline is missed (counted from the first answer on; the frames before it
// went to a client still starting); a client that disconnects is waited for again.
// With the sim robot it also publishes the camera images as the robot's cameras would:
// WRITES  naoloop/camera_image (image QoS; robot_id's key, image_rate_hz per camera) rendered from
//         the simulated robot's true camera poses, which only this process knows.
// stats_out (at exit): "cycles" (frames sent), "answered", "missed_cycles", "cycles_before_first_answer",
// "malformed_answers",
// "clients".
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "platform/dds/cli_options.h"
#include "robot/sensing/fake_lola_robots.h"

namespace naoloop::sensing {

struct FakeLolaConfig {
  std::string socket_path = "/tmp/robocup";
  std::string robot_kind = "standing";  // standing | physics | sim | replay
  std::string replay_file;
  std::string record_out;
  std::string stats_out;
  std::string body_id = "P0000000000000000000";
  double duration_s = 0.0;  // wall time from the start; 0: until SIGINT/SIGTERM
  // sim only
  std::string robot_id;  // the key of the camera images
  std::uint64_t seed = 1;
  std::string hidden_file;
  std::string truth_out;
  double backlash_deg = 0.15;
  double image_rate_hz = 5.0;
  int image_width_px = 640;
  int image_height_px = 480;
  std::string image_encoding = "yuv422";
};

struct FakeLolaCounts {
  std::uint64_t cycles = 0;
  std::uint64_t answered = 0;
  std::uint64_t missed = 0;               // no answer before the next frame, after the first answer
  std::uint64_t before_first_answer = 0;  // frames sent before the client's first answer
  std::uint64_t malformed = 0;
  std::uint64_t clients = 0;
};

// Serves until shutdown or duration_s; returns the counts (also written to stats_out).
FakeLolaCounts run_fake_lola(const FakeLolaConfig& config, const dds::DdsOptions& dds_options);

}  // namespace naoloop::sensing
