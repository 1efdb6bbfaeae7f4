#include "motion/stability_control/request_schedule.h"

#include <algorithm>

namespace naoloop::stability_control {

void RequestSchedule::add(const msg::WalkRequest& request) {
  auto key = [](const msg::WalkRequest& r) { return std::make_pair(r.start_cycle(), r.request_id()); };
  for (const auto& r : pending_) {
    if (r.request_id() == request.request_id() && r.start_cycle() == request.start_cycle()) return;  // again
  }
  auto at =
      std::upper_bound(pending_.begin(), pending_.end(), request,
                       [&](const msg::WalkRequest& a, const msg::WalkRequest& b) { return key(a) < key(b); });
  pending_.insert(at, request);
}

std::vector<msg::WalkRequest> RequestSchedule::due(std::uint64_t cycle) {
  std::vector<msg::WalkRequest> out;
  auto end = pending_.begin();
  while (end != pending_.end() && end->start_cycle() <= cycle) ++end;
  out.assign(pending_.begin(), end);
  pending_.erase(pending_.begin(), end);
  return out;
}

}  // namespace naoloop::stability_control
