// Foxglove's time as JSON: {"sec": S, "nsec": N} from nanoseconds.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>

namespace naoloop::foxglove {

inline nlohmann::json json_time(std::uint64_t stamp_ns) {
  return {{"sec", stamp_ns / 1000000000u}, {"nsec", stamp_ns % 1000000000u}};
}

}  // namespace naoloop::foxglove
