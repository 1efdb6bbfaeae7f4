// External pushes in the order they apply (no DDS, no physics): the sensing backend asks, before
// the step from frame `cycle` to frame `cycle + 1`, which pushes start there.
//
// A push's start_cycle is the sensor sequence number at which its force begins (the step after that
// frame was published); 0 means at once (the next step). Pushes of one cycle apply in push_id order.
// A push that arrives after its start cycle is late:
//   lockstep  refused (the run would depend on when it arrived; reproducible runs name a later cycle)
//   realtime  applied at once
#pragma once

#include <cstdint>
#include <vector>

#include "platform/dds/messages.h"

namespace naoloop::sensing {

enum class PushTiming { kLockstep, kRealtime };

class PushSchedule {
 public:
  explicit PushSchedule(PushTiming timing) : timing_(timing) {}

  void add(const msg::PushCommand& push);

  struct Due {
    std::vector<msg::PushCommand> apply;  // start now, in (start_cycle, push_id) order
    std::vector<msg::PushCommand> late;   // refused: past their start cycle (lockstep only)
  };
  // The pushes due before the step from frame `cycle`, removed from the schedule.
  Due due(std::uint64_t cycle);
  std::size_t pending() const { return pending_.size(); }

 private:
  PushTiming timing_;
  std::vector<msg::PushCommand> pending_;  // sorted by (start_cycle, push_id)
};

}  // namespace naoloop::sensing
