// Pushes on a simulated robot over DDS (naoloop/push_command): `naoloop push` and
// `naoloop demo-walk --push-at-s` build them here and send them through PushSender.
//
// Directions name where the push comes from, in the world frame of the simulation (x forward along
// the robot's initial heading, y left, z up): front = a force towards -x, back = towards +x,
// left = towards -y, right = towards +y. The force is impulse / duration, constant over duration_s.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>

#include "platform/dds/discovery_monitor.h"
#include "platform/dds/messages.h"
#include "platform/util/stop_signal.h"

namespace naoloop::stability_control {

enum class PushDirection { kFront, kBack, kLeft, kRight };

// "front", "back", "left", "right"; util::InputError(flag) for anything else.
PushDirection parse_push_direction(const std::string& text, const std::string& flag);
const char* push_direction_name(PushDirection direction);

struct PushSpec {
  std::string robot;
  std::uint32_t push_id = 1;
  double impulse_ns = 0.0;  // N s, > 0
  PushDirection direction = PushDirection::kFront;
  double duration_s = 0.1;
  std::uint64_t start_cycle = 0;  // 0: at once
  std::string body = "torso";
};

// World-frame force of the push, newtons.
std::array<double, 3> push_force_n(PushDirection direction, double impulse_ns, double duration_s);

// The message; util::InputError naming the flag for an impulse outside (0, 200] N s, a duration
// outside (0, 5] s or an empty body.
msg::PushCommand make_push_command(const PushSpec& spec, const std::string& flag_prefix = "--");

class PushSender {
 public:
  // `discovery` must be the listener `participant` was created with.
  PushSender(dds::Participant& participant, const dds::DiscoveryMonitor& discovery, std::string robot);

  // True once the robot's sensing service (the participant "sensing/<robot>") has a push reader
  // and this writer matched a reader. Waits up to timeout_s (false then, or once `stop` is
  // requested); `check` is called while it waits (it throws to give up).
  bool wait_for_robot(double timeout_s, const util::StopSignal& stop,
                      const std::function<void()>& check = nullptr);
  // Stamps the push with the time it is sent, writes it and waits up to timeout_s for every
  // matched reader to acknowledge it.
  bool send(msg::PushCommand& push, double timeout_s);
  bool robot_ready() const;

 private:
  const dds::DiscoveryMonitor& discovery_;
  std::string robot_;
  dds::PushCommandWriter writer_;
};

}  // namespace naoloop::stability_control
