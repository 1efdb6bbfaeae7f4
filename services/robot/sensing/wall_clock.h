// The stamp every sample and status of the robot side carries: wall-clock time (CLOCK_REALTIME) in
// nanoseconds since the Unix epoch, so the station can compare stamps of different robots.
#pragma once

#include <chrono>
#include <cstdint>

namespace naoloop::sensing {

inline std::uint64_t wall_clock_ns() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

}  // namespace naoloop::sensing
