// Base64 (RFC 4648, with padding): how JSON carries the bytes fields of Foxglove's schemas.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace naoloop::foxglove {

// Appends the base64 text of `size` bytes to `out`.
void append_base64(const std::uint8_t* data, std::size_t size, std::string& out);

}  // namespace naoloop::foxglove
