// Joins one sensor frame from its three topics: the joint state, inertial state and foot pressure
// the sensing service publishes with one sequence number each cycle. The topics arrive on separate
// readers in any order; a frame is complete when all three of its samples are in.
#pragma once

#include <cstdint>
#include <map>
#include <optional>

#include "platform/dds/messages.h"

namespace naoloop::stability_control {

struct SensorFrame {
  std::uint64_t sequence_number = 0;
  msg::JointState joints;
  msg::InertialState inertial;
  msg::FootPressure feet;
  std::uint64_t completed_ns = 0;  // CLOCK_REALTIME when its last sample arrived
};

class FrameAssembler {
 public:
  // Partial frames kept at most (older ones are dropped as new ones arrive).
  static constexpr std::size_t kMaxPending = 16;

  void add(const msg::JointState& m, std::uint64_t now_ns);
  void add(const msg::InertialState& m, std::uint64_t now_ns);
  void add(const msg::FootPressure& m, std::uint64_t now_ns);

  // The newest complete frame, removed with every older frame (complete or not); nullopt if none.
  // `skipped` (if given) receives how many complete frames older than it were dropped unread.
  std::optional<SensorFrame> take_newest(std::uint64_t* skipped = nullptr);
  // The highest sequence number any sample has carried (0 before the first).
  std::uint64_t newest_seen() const { return newest_seen_; }

 private:
  struct Pending {
    std::optional<msg::JointState> joints;
    std::optional<msg::InertialState> inertial;
    std::optional<msg::FootPressure> feet;
    std::uint64_t last_ns = 0;
    bool complete() const { return joints && inertial && feet; }
  };
  Pending& slot(std::uint64_t sequence_number, std::uint64_t now_ns);

  std::map<std::uint64_t, Pending> pending_;
  std::uint64_t newest_seen_ = 0;
};

}  // namespace naoloop::stability_control
