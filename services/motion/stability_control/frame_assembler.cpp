#include "motion/stability_control/frame_assembler.h"

#include <algorithm>

namespace naoloop::stability_control {

FrameAssembler::Pending& FrameAssembler::slot(std::uint64_t sequence_number, std::uint64_t now_ns) {
  newest_seen_ = std::max(newest_seen_, sequence_number);
  pending_[sequence_number].last_ns = now_ns;
  while (pending_.size() > kMaxPending) pending_.erase(pending_.begin());
  Pending& p = pending_[sequence_number];  // again: an old frame may just have been dropped
  p.last_ns = now_ns;
  return p;
}

void FrameAssembler::add(const msg::JointState& m, std::uint64_t now_ns) {
  slot(m.sequence_number(), now_ns).joints = m;
}

void FrameAssembler::add(const msg::InertialState& m, std::uint64_t now_ns) {
  slot(m.sequence_number(), now_ns).inertial = m;
}

void FrameAssembler::add(const msg::FootPressure& m, std::uint64_t now_ns) {
  slot(m.sequence_number(), now_ns).feet = m;
}

std::optional<SensorFrame> FrameAssembler::take_newest(std::uint64_t* skipped) {
  auto newest = pending_.end();
  std::uint64_t complete = 0;
  for (auto it = pending_.begin(); it != pending_.end(); ++it) {
    if (it->second.complete()) {
      newest = it;
      ++complete;
    }
  }
  if (skipped != nullptr) *skipped = complete > 0 ? complete - 1 : 0;
  if (newest == pending_.end()) return std::nullopt;
  SensorFrame frame;
  frame.sequence_number = newest->first;
  frame.joints = *newest->second.joints;
  frame.inertial = *newest->second.inertial;
  frame.feet = *newest->second.feet;
  frame.completed_ns = newest->second.last_ns;
  pending_.erase(pending_.begin(), std::next(newest));
  return frame;
}

}  // namespace naoloop::stability_control
