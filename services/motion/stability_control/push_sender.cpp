#include "motion/stability_control/push_sender.h"

#include <chrono>
#include <cmath>
#include <thread>

#include "platform/util/clock.h"
#include "platform/util/input_error.h"

namespace naoloop::stability_control {
namespace {

constexpr double kMaxImpulseNs = 200.0;
constexpr double kMaxDurationS = 5.0;

using util::now_ns;

}  // namespace

PushDirection parse_push_direction(const std::string& text, const std::string& flag) {
  if (text == "front") return PushDirection::kFront;
  if (text == "back") return PushDirection::kBack;
  if (text == "left") return PushDirection::kLeft;
  if (text == "right") return PushDirection::kRight;
  throw util::InputError(flag, "", "unknown direction '" + text + "' (front, back, left or right)");
}

const char* push_direction_name(PushDirection direction) {
  switch (direction) {
    case PushDirection::kFront:
      return "front";
    case PushDirection::kBack:
      return "back";
    case PushDirection::kLeft:
      return "left";
    case PushDirection::kRight:
      return "right";
  }
  return "unknown";
}

std::array<double, 3> push_force_n(PushDirection direction, double impulse_ns, double duration_s) {
  const double f = impulse_ns / duration_s;
  switch (direction) {
    case PushDirection::kFront:
      return {-f, 0.0, 0.0};
    case PushDirection::kBack:
      return {f, 0.0, 0.0};
    case PushDirection::kLeft:
      return {0.0, -f, 0.0};
    case PushDirection::kRight:
      return {0.0, f, 0.0};
  }
  return {0.0, 0.0, 0.0};
}

msg::PushCommand make_push_command(const PushSpec& spec, const std::string& flag_prefix) {
  if (!(spec.impulse_ns > 0.0 && spec.impulse_ns <= kMaxImpulseNs)) {
    throw util::InputError(flag_prefix + "impulse-ns", "",
                           "must be in (0, " + std::to_string(static_cast<int>(kMaxImpulseNs)) + "] N s");
  }
  if (!(spec.duration_s > 0.0 && spec.duration_s <= kMaxDurationS)) {
    throw util::InputError(flag_prefix + "duration-s", "",
                           "must be in (0, " + std::to_string(static_cast<int>(kMaxDurationS)) + "] s");
  }
  if (spec.body.empty()) throw util::InputError(flag_prefix + "body", "", "is empty");
  msg::PushCommand m;
  m.robot_id(spec.robot);
  m.push_id(spec.push_id);
  m.start_cycle(spec.start_cycle);
  m.body(spec.body);
  m.force_n(push_force_n(spec.direction, spec.impulse_ns, spec.duration_s));
  m.duration_s(spec.duration_s);
  m.stamp_ns(now_ns());
  return m;
}

PushSender::PushSender(dds::Participant& participant, const dds::DiscoveryMonitor& discovery,
                       std::string robot)
    : discovery_(discovery), robot_(std::move(robot)), writer_(participant, dds::topics::kPushCommand) {}

bool PushSender::robot_ready() const {
  if (writer_.matched_readers() < 1) return false;
  const std::string name = "sensing/" + robot_;
  const auto topics = discovery_.topics();
  for (const auto& p : discovery_.participants()) {
    if (p.name != name) continue;
    for (const auto& t : topics) {
      if (t.name != dds::topics::kPushCommand.name) continue;
      for (const auto& reader : t.readers) {
        if (reader.rfind(p.guid_prefix, 0) == 0) return true;
      }
    }
  }
  return false;
}

bool PushSender::wait_for_robot(double timeout_s, const util::StopSignal& stop,
                                const std::function<void()>& check) {
  using Clock = std::chrono::steady_clock;
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  while (!robot_ready()) {
    if (check) check();
    if (Clock::now() > deadline || stop.wait_for(std::chrono::milliseconds(20))) return false;
  }
  return true;
}

bool PushSender::send(msg::PushCommand& push, double timeout_s) {
  push.stamp_ns(now_ns());
  if (!writer_.write(push)) return false;
  return writer_.get().wait_for_acknowledgments(eprosima::fastrtps::Duration_t(timeout_s)) ==
         eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
}

}  // namespace naoloop::stability_control
