// The motion loop's timing as the robot sees it (the sensing service's physics backend):
//   latency   command received (CLOCK_REALTIME, on arrival) minus the answered frame's sensor stamp,
//             the first command per frame only
//   missed    cycles whose previous frame had no answer in time (real time: before the cycle's start;
//             lockstep: within the wait bound), counted from the first command on
//   jitter    cycle start minus its deadline (real time only)
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "platform/util/percentiles.h"

namespace naoloop::sensing {

nlohmann::ordered_json to_json(const util::Percentiles& p);

class LoopStats {
 public:
  void add_latency_ms(double ms) { latency_ms_.push_back(ms); }
  void add_jitter_ms(double ms) { jitter_ms_.push_back(ms); }
  void count_cycle() { ++cycles_; }
  void count_missed() { ++missed_; }
  void count_overrun() { ++overruns_; }
  void count_before_first_command() { ++before_first_; }

  std::uint64_t cycles() const { return cycles_; }
  std::uint64_t missed() const { return missed_; }
  // "latency_ms", "jitter_ms" (percentiles), "cycles", "missed_cycles", "overruns",
  // "cycles_before_first_command", "commands".
  nlohmann::ordered_json to_json() const;

 private:
  std::vector<double> latency_ms_;
  std::vector<double> jitter_ms_;
  std::uint64_t cycles_ = 0, missed_ = 0, overruns_ = 0, before_first_ = 0;
};

}  // namespace naoloop::sensing
