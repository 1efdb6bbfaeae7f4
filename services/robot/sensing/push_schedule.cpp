#include "robot/sensing/push_schedule.h"

#include <algorithm>
#include <utility>

namespace naoloop::sensing {
namespace {

std::pair<std::uint64_t, std::uint32_t> order(const msg::PushCommand& p) {
  return {p.start_cycle(), p.push_id()};
}

}  // namespace

void PushSchedule::add(const msg::PushCommand& push) {
  const auto at = std::upper_bound(
      pending_.begin(), pending_.end(), push,
      [](const msg::PushCommand& a, const msg::PushCommand& b) { return order(a) < order(b); });
  pending_.insert(at, push);
}

PushSchedule::Due PushSchedule::due(std::uint64_t cycle) {
  Due out;
  auto it = pending_.begin();
  for (; it != pending_.end() && it->start_cycle() <= cycle; ++it) {
    const bool late = it->start_cycle() != 0 && it->start_cycle() < cycle;
    if (late && timing_ == PushTiming::kLockstep) {
      out.late.push_back(*it);
    } else {
      out.apply.push_back(*it);
    }
  }
  pending_.erase(pending_.begin(), it);
  return out;
}

}  // namespace naoloop::sensing
