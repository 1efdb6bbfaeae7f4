// Walk requests in the order they apply: each at its start_cycle (the sensor sequence number from
// which it holds; 0 = at once, i.e. at the next frame). A request that arrives after its start cycle
// applies at the next frame. Requests of one cycle apply in request_id order (the last one holds).
#pragma once

#include <cstdint>
#include <vector>

#include "platform/dds/messages.h"

namespace naoloop::stability_control {

class RequestSchedule {
 public:
  void add(const msg::WalkRequest& request);
  // The requests due at frame `cycle`, oldest first, removed from the schedule.
  std::vector<msg::WalkRequest> due(std::uint64_t cycle);
  std::size_t pending() const { return pending_.size(); }

 private:
  std::vector<msg::WalkRequest> pending_;  // sorted by (start_cycle, request_id)
};

}  // namespace naoloop::stability_control
