#include "self_localization/odometry_track.h"

namespace naoloop::self_localization {

void OdometryTrack::add(std::uint64_t stamp_ns, std::uint64_t cycle, const std::string& engine,
                        const field::FieldPose& since_start, bool fallen) {
  OdometrySample s{stamp_ns, cycle, engine, since_start, false, fallen};
  if (!samples_.empty()) {
    const OdometrySample& last = samples_.back();
    if (stamp_ns < last.stamp_ns) return;  // out of order: a stream keeps its order, so a stale sample
    s.restart = engine != last.engine || cycle < last.cycle;
  }
  if (s.restart) ++restarts_;
  samples_.push_back(s);
  while (samples_.size() > max_samples_) {
    samples_.pop_front();
    front_taken_ = false;
  }
}

bool OdometryTrack::covers(std::uint64_t stamp_ns) const {
  return !samples_.empty() && samples_.back().stamp_ns >= stamp_ns;
}

std::optional<OdometryAtFrame> OdometryTrack::take_for_frame(std::uint64_t stamp_ns) {
  if (samples_.empty()) return std::nullopt;
  std::size_t pick = 0;
  for (std::size_t k = 0; k < samples_.size() && samples_[k].stamp_ns <= stamp_ns; ++k) pick = k;
  // A restart between the previous frame's sample (the front, once taken) and this one.
  bool restarted = false;
  for (std::size_t k = front_taken_ ? 1 : 0; k <= pick; ++k) restarted = restarted || samples_[k].restart;
  const OdometryAtFrame out{samples_[pick].since_start, restarted, samples_[pick].fallen};
  // What is older than the picked sample is no frame's any more (frames come in order).
  samples_.erase(samples_.begin(), samples_.begin() + static_cast<std::ptrdiff_t>(pick));
  front_taken_ = true;
  return out;
}

}  // namespace naoloop::self_localization
