#include "robot_io/fakes/fake_lola_server.h"

#include <time.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "calibration/offsets/robot_offsets.h"

namespace naoloop::fakes {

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
// answer, actuate), step the robot, sleep to the next deadline.
class Server {
 public:
  Server(const FakeLolaServerConfig& config, FakeLolaRobot& robot)
      : config_(config), robot_(robot), port_(config.socket_path, config.record_out, "naoloop fake-lola") {
    std::cout << "fake LoLA (" << config.robot_kind << ") serving " << config.socket_path << std::endl;
  }

  FakeLolaCounts serve(const util::StopSignal& stop) {
    const std::int64_t end_ns =
        config_.duration_s > 0.0 ? monotonic_ns() + static_cast<std::int64_t>(config_.duration_s * 1e9) : 0;
    std::int64_t deadline = monotonic_ns();
    while (!stop.requested() && (end_ns == 0 || monotonic_ns() < end_ns)) {
      if (!port_.connected()) {
        if (!port_.accept(std::chrono::milliseconds(200))) continue;
        deadline = monotonic_ns();
      }
      if (!exchange_one_cycle(deadline)) continue;  // the client is gone: wait for one again
      robot_.step();
      sleep_until_ns(deadline);
      if (monotonic_ns() - deadline > 10 * kCycleNs) deadline = monotonic_ns();  // overloaded: no burst
    }
    port_.flush();
    const FakeLolaCounts& counts = port_.counts();
    write_stats(config_.stats_out, counts, config_.robot_kind);
    std::cerr << "naoloop fake-lola: " << counts.cycles << " cycles, " << counts.answered << " answered, "
              << counts.missed << " missed, " << counts.malformed << " malformed answers\n";
    return counts;
  }

 private:
  // Sends this cycle's frame and takes its answer; false when the connection was closed.
  bool exchange_one_cycle(std::int64_t& deadline) {
    if (!port_.send(robot_.sense())) return false;
    deadline += kCycleNs;
    const auto left_ms = std::max<std::int64_t>(0, (deadline - monotonic_ns()) / 1'000'000);
    if (const auto answer = port_.answer(std::chrono::milliseconds(left_ms))) robot_.actuate(*answer);
    return port_.connected();
  }

  const FakeLolaServerConfig& config_;
  FakeLolaRobot& robot_;
  LolaPort port_;
};

}  // namespace

FakeLolaCounts serve_fake_lola(const FakeLolaServerConfig& config, FakeLolaRobot& robot,
                               const util::StopSignal& stop) {
  Server server(config, robot);
  return server.serve(stop);
}

}  // namespace naoloop::fakes
