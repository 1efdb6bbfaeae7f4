#include "robot_io/fakes/fake_lola_server.h"

#include <time.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "calibration/offsets/robot_offsets.h"
#include "platform/util/input_error.h"
#include "robot_io/lola/codec.h"
#include "robot_io/lola/frame_stream.h"

namespace naoloop::fakes {

using lola::Bytes;
using lola::decode_actuator_frame;
using lola::FrameError;
using lola::FrameStream;
using lola::LolaListener;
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

// One serving run, phase by phase: accept a client, exchange one cycle with it (send, wait for the
// answer, record, actuate), step the robot, sleep to the next deadline.
class Server {
 public:
  Server(const FakeLolaServerConfig& config, FakeLolaRobot& robot)
      : config_(config),
        robot_(robot),
        record_(open_record(config.record_out)),
        listener_(config.socket_path) {
    std::cout << "fake LoLA (" << config.robot_kind << ") serving " << config.socket_path << std::endl;
  }

  FakeLolaCounts serve(const util::StopSignal& stop) {
    const std::int64_t end_ns =
        config_.duration_s > 0.0 ? monotonic_ns() + static_cast<std::int64_t>(config_.duration_s * 1e9) : 0;
    std::int64_t deadline = monotonic_ns();
    while (!stop.requested() && (end_ns == 0 || monotonic_ns() < end_ns)) {
      if (!client_ && !accept_client(deadline)) continue;
      if (!exchange_one_cycle(deadline)) continue;  // the client is gone: wait for one again
      robot_.step();
      sleep_until_ns(deadline);
      if (monotonic_ns() - deadline > 10 * kCycleNs) deadline = monotonic_ns();  // overloaded: no burst
    }
    if (record_) record_.flush();
    write_stats(config_.stats_out, counts_, config_.robot_kind);
    std::cerr << "naoloop fake-lola: " << counts_.cycles << " cycles, " << counts_.answered << " answered, "
              << counts_.missed << " missed, " << counts_.malformed << " malformed answers\n";
    return counts_;
  }

 private:
  static std::ofstream open_record(const std::string& path) {
    std::ofstream record;
    if (path.empty()) return record;
    record.open(path, std::ios::binary | std::ios::trunc);
    if (!record) throw util::InputError("--record-out", "", "cannot write " + path);
    return record;
  }

  bool accept_client(std::int64_t& deadline) {
    client_ = listener_.accept(std::chrono::milliseconds(200));
    if (!client_) return false;
    ++counts_.clients;
    deadline = monotonic_ns();
    return true;
  }

  // Sends this cycle's frame and takes its answer; false when the connection was closed.
  bool exchange_one_cycle(std::int64_t& deadline) {
    try {
      client_->write(encode_sensor_frame(robot_.sense()));
      ++counts_.cycles;
      deadline += kCycleNs;
      const auto left_ms = std::max<std::int64_t>(0, (deadline - monotonic_ns()) / 1'000'000);
      if (const auto answer = newest_answer(std::chrono::milliseconds(left_ms))) {
        actuate(*answer);
      } else if (counts_.answered > 0) {
        ++counts_.missed;
      } else {
        ++counts_.before_first_answer;  // the client is still starting
      }
      return true;
    } catch (const FrameError& e) {
      std::cerr << "naoloop fake-lola: " << e.what() << "; closing the connection\n";
    } catch (const std::runtime_error& e) {
      std::cerr << "naoloop fake-lola: " << e.what() << "; waiting for a client again\n";
    }
    client_.reset();
    return false;
  }

  // The newest answer within `timeout`; an answer that came too late for its cycle is still
  // queued: every one is recorded, the newest used.
  std::optional<Bytes> newest_answer(std::chrono::milliseconds timeout) {
    auto answer = client_->read(timeout);
    while (answer) {
      auto newer = client_->read(std::chrono::milliseconds(0));
      if (!newer) break;
      record(*answer);
      answer = std::move(newer);
    }
    if (answer) record(*answer);
    return answer;
  }

  void record(const Bytes& answer) {
    if (record_)
      record_.write(reinterpret_cast<const char*>(answer.data()),
                    static_cast<std::streamsize>(answer.size()));
  }

  void actuate(const Bytes& answer) {
    try {
      robot_.actuate(decode_actuator_frame(answer));
      ++counts_.answered;
    } catch (const FrameError& e) {
      if (counts_.malformed++ < 5)
        std::cerr << "naoloop fake-lola: answer " << counts_.cycles << ": " << e.what() << "\n";
    }
  }

  const FakeLolaServerConfig& config_;
  FakeLolaRobot& robot_;
  std::ofstream record_;
  LolaListener listener_;  // last: a client that connects is served at once
  std::unique_ptr<FrameStream> client_;
  FakeLolaCounts counts_;
};

}  // namespace

FakeLolaCounts serve_fake_lola(const FakeLolaServerConfig& config, FakeLolaRobot& robot,
                               const util::StopSignal& stop) {
  Server server(config, robot);
  return server.serve(stop);
}

}  // namespace naoloop::fakes
