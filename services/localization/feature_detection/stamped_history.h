// The last samples of a robot's sensor stream, by stamp, so an image is placed with the joint angles,
// torso angles and foot pressure of its own exposure rather than whatever arrived last (the head
// turns and the gait sways while an image waits to be processed).
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>

namespace naoloop::feature_detection {

template <typename Sample>
class StampedHistory {
 public:
  explicit StampedHistory(std::size_t max_samples = 64) : max_samples_(max_samples) {}

  // Samples come in stamp order; one older than the newest kept restarts the history (a clock that
  // went back: another run of the robot's software).
  void add(std::uint64_t stamp_ns, const Sample& sample) {
    if (!samples_.empty() && stamp_ns < samples_.back().stamp_ns) samples_.clear();
    samples_.push_back({stamp_ns, sample});
    if (samples_.size() > max_samples_) samples_.pop_front();
  }
  bool empty() const { return samples_.empty(); }
  // The sample whose stamp is nearest `stamp_ns` (the newer on a tie); empty before the first.
  std::optional<Sample> nearest(std::uint64_t stamp_ns) const {
    if (samples_.empty()) return std::nullopt;
    const Entry* best = &samples_.front();
    for (const Entry& e : samples_) {
      if (distance(e.stamp_ns, stamp_ns) <= distance(best->stamp_ns, stamp_ns)) best = &e;
    }
    return best->sample;
  }

 private:
  struct Entry {
    std::uint64_t stamp_ns;
    Sample sample;
  };
  static std::uint64_t distance(std::uint64_t a, std::uint64_t b) { return a > b ? a - b : b - a; }
  std::size_t max_samples_;
  std::deque<Entry> samples_;
};

}  // namespace naoloop::feature_detection
