// What `naoloop bench-loop` and `naoloop demo-walk` share: a raw Fast DDS round trip of the motion
// loop's payload and the walk requests of a scenario.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "platform/dds/messages.h"
#include "platform/util/percentiles.h"
#include "platform/util/stop_signal.h"

namespace naoloop::stability_control {

// The baseline: this process publishes JointState at `rate_hz` (robot id `robot`), a child process
// (`naoloop raw-echo`) answers each with a JointCommand from its listener thread, no physics, no
// walking. Latency = answer received minus the JointState's stamp, as the motion loop measures it.
// After `stop` is requested it ends early (the result is then partial).
struct RoundTripResult {
  util::Percentiles latency_ms;
  std::uint64_t sent = 0;
  std::uint64_t answered = 0;
};
RoundTripResult measure_raw_round_trip(const dds::DdsOptions& dds_options, double seconds, double rate_hz,
                                       const util::StopSignal& stop, int rt_priority = 0);

// The echo side (the hidden `naoloop raw-echo` command): answers every JointState of `robot` until
// `stop` is requested.
void run_raw_echo(const dds::DdsOptions& dds_options, const std::string& robot, const util::StopSignal& stop);

// Publishes walk requests (reliable, transient local) and waits until the stability service has them.
class WalkRequestSender {
 public:
  WalkRequestSender(dds::Participant& participant, std::string robot);
  void send(std::uint32_t request_id, std::uint64_t start_cycle, msg::MotionMode mode, double forward_mps);
  // Waits (up to timeout_s) for a reader to match and acknowledge every request; false on timeout
  // or once `stop` is requested. `check` is called while it waits (it throws to give up, e.g. when
  // the stability service died).
  bool wait_delivered(double timeout_s, const util::StopSignal& stop,
                      const std::function<void()>& check = nullptr);

 private:
  std::string robot_;
  dds::WalkRequestWriter writer_;
};

}  // namespace naoloop::stability_control
