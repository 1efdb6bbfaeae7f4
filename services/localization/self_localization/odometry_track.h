// The walking engine's odometry as it arrives, so each camera frame is moved by the odometry of its
// own time: the newest pose at or before the frame's exposure, not whatever arrived last.
//
// A restart: the engine started again (another engine name, or a cycle number that went back); the
// poses before it and after it are in different odometry frames, so no motion is taken across it.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>

#include "localization/field/field_pose.h"

namespace naoloop::self_localization {

struct OdometrySample {
  std::uint64_t stamp_ns = 0;
  std::uint64_t cycle = 0;
  std::string engine;
  field::FieldPose since_start;
  bool restart = false;  // the first sample of a new odometry frame
  bool fallen = false;   // the robot lay (Odometry.fallen)
};

struct OdometryAtFrame {
  field::FieldPose since_start;
  bool restarted = false;  // a restart since the previous frame's sample
  bool fallen = false;     // the robot lay at the frame's time
};

class OdometryTrack {
 public:
  explicit OdometryTrack(std::size_t max_samples = 1000) : max_samples_(max_samples) {}

  void add(std::uint64_t stamp_ns, std::uint64_t cycle, const std::string& engine,
           const field::FieldPose& since_start, bool fallen = false);
  // True when a sample at or after `stamp_ns` has arrived (the frame's odometry is known).
  bool covers(std::uint64_t stamp_ns) const;
  bool empty() const { return samples_.empty(); }
  // The newest sample at or before `stamp_ns` (the oldest one kept if every sample is later), and
  // whether a restart lies between it and the sample the previous call returned. Empty before any.
  std::optional<OdometryAtFrame> take_for_frame(std::uint64_t stamp_ns);
  std::uint64_t restarts() const { return restarts_; }

 private:
  std::size_t max_samples_;
  std::deque<OdometrySample> samples_;
  std::uint64_t restarts_ = 0;
  bool front_taken_ = false;  // samples_.front() is the sample the previous frame took
};

}  // namespace naoloop::self_localization
