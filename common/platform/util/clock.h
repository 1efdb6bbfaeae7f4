// The wall clock as the wire carries it: nanoseconds since the Unix epoch (every `stamp_ns`).
#pragma once

#include <chrono>
#include <cstdint>

namespace naoloop::util {

inline std::uint64_t now_ns() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

}  // namespace naoloop::util
