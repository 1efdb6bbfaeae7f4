#include "motion/stability_control/motion_loop_run.h"

#include <time.h>

#include <atomic>
#include <chrono>
#include <iostream>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "platform/launch/executable_dir.h"
#include "platform/launch/service_launch.h"
#include "platform/robot/nao_joints.h"
#include "platform/util/child_process.h"
#include "platform/util/clock.h"

namespace naoloop::stability_control {
namespace {

using util::now_ns;

constexpr const char* kRawRobot = "raw-round-trip";

}  // namespace

void run_raw_echo(const dds::DdsOptions& dds_options, const std::string& robot,
                  const util::StopSignal& stop) {
  dds::Participant participant(dds_options, "raw-echo/" + robot);
  dds::JointCommandWriter writer(participant, dds::topics::kJointCommand);
  msg::JointCommand answer;
  answer.robot_id(robot);
  std::mutex mutex;
  dds::JointStateReader reader(participant, dds::topics::kJointState,
                               [&](const msg::JointState& m, const auto&) {
                                 if (m.robot_id() != robot) return;
                                 std::lock_guard<std::mutex> lock(mutex);
                                 answer.cycle(m.sequence_number());
                                 answer.sensor_stamp_ns(m.stamp_ns());
                                 answer.position_rad(m.commanded_rad());
                                 answer.stiffness(m.stiffness());
                                 answer.stamp_ns(now_ns());
                                 writer.write(answer);
                               });
  std::cout << "echoing" << std::endl;
  while (!stop.wait_for(std::chrono::milliseconds(200))) {
  }
}

RoundTripResult measure_raw_round_trip(const dds::DdsOptions& dds_options, double seconds, double rate_hz,
                                       const util::StopSignal& stop, int rt_priority) {
  dds::Participant participant(dds_options, "raw-round-trip");
  dds::JointStateWriter writer(participant, dds::topics::kJointState);
  std::mutex mutex;
  std::vector<double> latency_ms;
  std::uint64_t last_answered = 0;
  bool measuring = false;
  dds::JointCommandReader reader(
      participant, dds::topics::kJointCommand, [&](const msg::JointCommand& m, const auto&) {
        if (m.robot_id() != kRawRobot) return;
        const std::uint64_t received = now_ns();
        std::lock_guard<std::mutex> lock(mutex);
        if (!measuring || m.cycle() <= last_answered) return;
        last_answered = m.cycle();
        latency_ms.push_back((static_cast<double>(received) - static_cast<double>(m.sensor_stamp_ns())) *
                             1e-6);
      });
  const launch::RawEchoLaunch echo_launch{kRawRobot, rt_priority, launch::ChildDds::from(dds_options)};
  util::ChildProcess echo(echo_launch.argv(launch::executable_dir()), true);
  if (!echo.read_line(std::chrono::seconds(20))) throw std::runtime_error("naoloop raw-echo did not start");
  using Clock = std::chrono::steady_clock;
  const auto match_deadline = Clock::now() + std::chrono::seconds(20);
  while (writer.matched_readers() < 1 || reader.matched_writers() < 1) {
    if (Clock::now() > match_deadline) throw std::runtime_error("naoloop raw-echo never matched");
    if (stop.wait_for(std::chrono::milliseconds(20))) return {};
  }
  msg::JointState state;
  state.robot_id(kRawRobot);
  std::array<double, robot::kNumJoints> ones;
  ones.fill(1.0);
  state.stiffness(ones);
  const std::int64_t period_ns = static_cast<std::int64_t>(1e9 / rate_hz);
  const std::uint64_t warmup = static_cast<std::uint64_t>(rate_hz * 0.5);
  const std::uint64_t cycles = warmup + static_cast<std::uint64_t>(seconds * rate_hz);
  timespec next;
  clock_gettime(CLOCK_MONOTONIC, &next);
  RoundTripResult result;
  for (std::uint64_t k = 1; k <= cycles && !stop.requested(); ++k) {
    if (k == warmup + 1) {
      std::lock_guard<std::mutex> lock(mutex);
      measuring = true;
    }
    state.sequence_number(k);
    state.stamp_ns(now_ns());
    writer.write(state);
    if (k > warmup) ++result.sent;
    const std::int64_t ns = next.tv_nsec + period_ns;
    next.tv_sec += static_cast<time_t>(ns / 1'000'000'000);
    next.tv_nsec = static_cast<long>(ns % 1'000'000'000);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr) == EINTR) {
    }
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the last answers
  echo.stop();
  std::lock_guard<std::mutex> lock(mutex);
  measuring = false;
  result.answered = latency_ms.size();
  result.latency_ms = util::percentiles(latency_ms);
  return result;
}

WalkRequestSender::WalkRequestSender(dds::Participant& participant, std::string robot)
    : robot_(std::move(robot)), writer_(participant, dds::topics::kWalkRequest) {}

void WalkRequestSender::send(std::uint32_t request_id, std::uint64_t start_cycle, msg::MotionMode mode,
                             double forward_mps) {
  msg::WalkRequest r;
  r.robot_id(robot_);
  r.request_id(request_id);
  r.start_cycle(start_cycle);
  r.mode(mode);
  r.forward_mps(forward_mps);
  r.kick_foot(msg::KICK_LEFT);
  r.stamp_ns(now_ns());
  if (!writer_.write(r)) throw std::runtime_error("the walk request could not be sent");
}

bool WalkRequestSender::wait_delivered(double timeout_s, const util::StopSignal& stop,
                                       const std::function<void()>& check) {
  using Clock = std::chrono::steady_clock;
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  while (true) {
    if (check) check();
    if (writer_.matched_readers() >= 1 &&
        writer_.get().wait_for_acknowledgments(eprosima::fastrtps::Duration_t(0.2)) ==
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      return true;
    }
    if (Clock::now() > deadline || stop.wait_for(std::chrono::milliseconds(20))) return false;
  }
}

}  // namespace naoloop::stability_control
