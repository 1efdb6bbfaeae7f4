// The whole of a file that must not be longer than a limit, checked before anything is read, so a
// huge or endless file (a device, a pipe of a hostile size) is refused instead of filling memory.
#pragma once

#include <cstdint>
#include <string>

namespace naoloop::util {

// Throws InputError(path, "", ...): "cannot read the <kind> file", or "the <kind> file has N bytes,
// more than the M allowed (<limit_name>)" (a pipe's N is "more than M"). Reads pipes and devices
// too (bash's process substitution, /dev/stdin).
std::string read_bounded_file(const std::string& path, std::uint64_t max_bytes, const std::string& kind,
                              const std::string& limit_name);

}  // namespace naoloop::util
