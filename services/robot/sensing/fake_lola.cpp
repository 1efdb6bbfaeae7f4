#include "robot/sensing/fake_lola.h"

#include <time.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "calibration/offsets/robot_offsets.h"
#include "platform/dds/messages.h"
#include "platform/util/input_error.h"
#include "platform/util/shutdown_signal.h"
#include "robot/sensing/sim_camera_stream.h"
#include "robot_io/lola/codec.h"
#include "robot_io/lola/frame_stream.h"

namespace naoloop::sensing {
namespace {

constexpr std::int64_t kCycleNs = 12'000'000;

std::int64_t monotonic_ns() {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

void sleep_until_ns(std::int64_t ns) {
  timespec t;
  t.tv_sec = static_cast<time_t>(ns / 1'000'000'000);
  t.tv_nsec = static_cast<long>(ns % 1'000'000'000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &t, nullptr) == EINTR) {
  }
}

// The test rig's record of the hidden parameters (the format of rig::load_hidden_parameters).
void write_truth(const std::string& path, const std::string& robot_id,
                 const calibration::ParamVector& hidden) {
  std::string text = "# hidden parameters of simulated robot " + robot_id +
                     " behind fake LoLA (test rig only)\noffsets_deg:\n";
  for (int p = 0; p < calibration::kNumParams; ++p) {
    char line[96];
    std::snprintf(line, sizeof(line), "  %s: %.12f\n", calibration::kParamNames[p], hidden[p] * 180.0 / M_PI);
    text += line;
  }
  offsets::write_atomically(path, text);
}

// The robot's two cameras: rendered from the simulated robot's true camera poses and published by
// a participant of their own.
class CameraPublisher {
 public:
  CameraPublisher(const dds::DdsOptions& dds_options, const FakeLolaConfig& config, SimLolaRobot& robot)
      : participant_(dds_options, "fake-lola-cameras/" + config.robot_id),
        writer_(participant_, dds::topics::kCameraImage),
        stream_(
            writer_,
            SimCameraStreamConfig{config.robot_id, config.seed, config.image_rate_hz, config.image_width_px,
                                  config.image_height_px, config.image_encoding, "naoloop fake-lola"},
            [&robot](kinematics::CameraId camera) { return robot.camera_pose(camera); }) {}

 private:
  dds::Participant participant_;
  dds::CameraImageWriter writer_;
  SimCameraStream stream_;  // last: it writes on writer_
};

void write_stats(const std::string& path, const FakeLolaCounts& c, const std::string& kind) {
  if (path.empty()) return;
  const nlohmann::ordered_json doc = {{"robot", kind},
                                      {"cycle_s", kCycleNs * 1e-9},
                                      {"cycles", c.cycles},
                                      {"answered", c.answered},
                                      {"missed_cycles", c.missed},
                                      {"cycles_before_first_answer", c.before_first_answer},
                                      {"malformed_answers", c.malformed},
                                      {"clients", c.clients}};
  offsets::write_atomically(path, doc.dump(2) + "\n");
}

}  // namespace

FakeLolaCounts run_fake_lola(const FakeLolaConfig& config, const dds::DdsOptions& dds_options) {
  std::unique_ptr<FakeLolaRobot> robot;
  SimLolaRobot* sim = nullptr;
  if (config.robot_kind == "standing") {
    robot = make_standing_robot(config.body_id);
  } else if (config.robot_kind == "replay") {
    robot = make_replay_robot(config.replay_file);
  } else if (config.robot_kind == "physics") {
#ifdef NAOLOOP_HAVE_PHYSICS
    robot = make_physics_robot(config.body_id, config.seed);
#else
    throw util::InputError("--physics", "", "this build has no physics simulation");
#endif
  } else if (config.robot_kind == "sim") {
    if (config.robot_id.empty())
      throw util::InputError("--robot", "", "is required with --sim (the images' key)");
    auto s =
        std::make_unique<SimLolaRobot>(config.body_id, config.seed, config.backlash_deg, config.hidden_file);
    sim = s.get();
    if (!config.truth_out.empty()) write_truth(config.truth_out, config.robot_id, s->hidden_parameters_rad());
    robot = std::move(s);
  } else {
    throw std::invalid_argument("unknown fake robot '" + config.robot_kind + "'");
  }
  std::ofstream record;
  if (!config.record_out.empty()) {
    record.open(config.record_out, std::ios::binary | std::ios::trunc);
    if (!record) throw util::InputError("--record-out", "", "cannot write " + config.record_out);
  }
  std::unique_ptr<CameraPublisher> cameras;
  if (sim != nullptr && config.image_rate_hz > 0.0)
    cameras = std::make_unique<CameraPublisher>(dds_options, config, *sim);
  lola::LolaListener listener(config.socket_path);  // last: a client that connects is served at once
  std::cout << "fake LoLA (" << config.robot_kind << ") serving " << config.socket_path << std::endl;

  FakeLolaCounts counts;
  const std::int64_t end_ns =
      config.duration_s > 0.0 ? monotonic_ns() + static_cast<std::int64_t>(config.duration_s * 1e9) : 0;
  std::unique_ptr<lola::FrameStream> client;
  std::int64_t deadline = monotonic_ns();
  while (!util::shutdown_requested() && (end_ns == 0 || monotonic_ns() < end_ns)) {
    if (!client) {
      client = listener.accept(std::chrono::milliseconds(200));
      if (!client) continue;
      ++counts.clients;
      deadline = monotonic_ns();
    }
    try {
      client->write(lola::encode_sensor_frame(robot->sense()));
      ++counts.cycles;
      deadline += kCycleNs;
      const auto left_ms = std::max<std::int64_t>(0, (deadline - monotonic_ns()) / 1'000'000);
      auto answer = client->read(std::chrono::milliseconds(left_ms));
      // An answer that came too late for its cycle is still queued: record it, use the newest.
      while (answer) {
        auto newer = client->read(std::chrono::milliseconds(0));
        if (!newer) break;
        if (record)
          record.write(reinterpret_cast<const char*>(answer->data()),
                       static_cast<std::streamsize>(answer->size()));
        answer = std::move(newer);
      }
      if (answer) {
        if (record)
          record.write(reinterpret_cast<const char*>(answer->data()),
                       static_cast<std::streamsize>(answer->size()));
        try {
          robot->actuate(lola::decode_actuator_frame(*answer));
          ++counts.answered;
        } catch (const lola::FrameError& e) {
          if (counts.malformed++ < 5)
            std::cerr << "naoloop fake-lola: answer " << counts.cycles << ": " << e.what() << "\n";
        }
      } else if (counts.answered > 0) {
        ++counts.missed;
      } else {
        ++counts.before_first_answer;  // the client is still starting
      }
    } catch (const lola::FrameError& e) {
      std::cerr << "naoloop fake-lola: " << e.what() << "; closing the connection\n";
      client.reset();
      continue;
    } catch (const std::runtime_error& e) {
      std::cerr << "naoloop fake-lola: " << e.what() << "; waiting for a client again\n";
      client.reset();
      continue;
    }
    robot->step();
    sleep_until_ns(deadline);
    if (monotonic_ns() - deadline > 10 * kCycleNs) deadline = monotonic_ns();  // overloaded: no burst
  }
  cameras.reset();
  if (record) record.flush();
  write_stats(config.stats_out, counts, config.robot_kind);
  std::cerr << "naoloop fake-lola: " << counts.cycles << " cycles, " << counts.answered << " answered, "
            << counts.missed << " missed, " << counts.malformed << " malformed answers\n";
  return counts;
}

}  // namespace naoloop::sensing
