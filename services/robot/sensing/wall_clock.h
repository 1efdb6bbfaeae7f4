// The stamp every sample and status of the robot side carries: wall-clock time (CLOCK_REALTIME) in
// nanoseconds since the Unix epoch, so the station can compare stamps of different robots.
#pragma once

#include <cstdint>

#include "platform/util/clock.h"

namespace naoloop::sensing {

inline std::uint64_t wall_clock_ns() { return util::now_ns(); }

}  // namespace naoloop::sensing
