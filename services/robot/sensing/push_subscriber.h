// The sensing service's end of naoloop/push_command: external pushes on the simulated robot.
//
// READS  naoloop/push_command (reliable, volatile, keep last 16; this robot's key only)
//
// A backend that simulates physics schedules each push (push_schedule.h) and, before every step,
// applies the ones due through its robot; stderr says when each push arrived, when it was applied
// and why one was refused (late in lockstep, an unknown body). A backend that cannot push (the
// calibration template, a real robot) builds it with a refusal reason: every push it receives is
// logged as refused with that reason and never applied.
//
// Built right after the participant, before the robot-id check's wait, so a sender that waits for
// this reader (`naoloop push`, `naoloop demo-walk --push-at-s`) finds it while the robot is still
// getting ready: a lockstep scenario's pushes arrive before its first frame.
#pragma once

#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

#include "platform/dds/messages.h"
#include "robot/sensing/push_schedule.h"

namespace naoloop::sensing {

class PushSubscriber {
 public:
  // Applies pushes with `timing`.
  PushSubscriber(dds::Participant& participant, std::string robot_id, PushTiming timing);
  // Refuses every push, saying `refusal` ("the calibration template has no physics").
  PushSubscriber(dds::Participant& participant, std::string robot_id, std::string refusal);

  // Called with each push due before the step from frame `cycle`; `push` applies it (and throws
  // util::InputError to refuse it, e.g. for an unknown body: logged, the run goes on).
  using PushFn = std::function<void(const msg::PushCommand&)>;
  void apply_due(std::uint64_t cycle, const PushFn& push);

  std::uint64_t received() const;
  std::uint64_t applied() const;
  std::uint64_t refused() const;

 private:
  void on_push(const msg::PushCommand& push);

  std::string robot_id_;
  std::string refusal_;  // empty: pushes are applied
  mutable std::mutex mutex_;
  PushSchedule schedule_;
  std::uint64_t received_ = 0, applied_ = 0, refused_ = 0;
  dds::PushCommandReader reader_;  // last: its callback uses the members above
};

// "15 N s: 150 N along (-1, 0, 0) for 0.1 s on torso" (for logs).
std::string describe_push(const msg::PushCommand& push);

}  // namespace naoloop::sensing
