// Text to an integer type, checked: the one way a flag, an environment variable, a file name or a
// path segment becomes an integer (instead of std::stoi, std::stoul, sscanf("%u")).
//
// Accepted: decimal digits, with one leading '-' for a signed type; the whole text is the number.
// Refused: empty text, spaces, a '+', a '-' for an unsigned type, anything after the digits
// ("12abc", "3.7"), and values outside the type (std::numeric_limits<T>) or the caller's [min, max].
// std::stoi skips spaces and throws out_of_range; sscanf("%u") reads "-1" as 4294967295.
#pragma once

#include <charconv>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>

#include "platform/util/input_error.h"

namespace naoloop::util {

// The value of `text` as a T, or nothing when it is not one (see above).
template <class T>
std::optional<T> integer_from_text(std::string_view text) {
  static_assert(std::is_integral_v<T> && !std::is_same_v<T, bool>, "an integer type");
  if (text.empty() || text.front() == '+') return std::nullopt;
  if (std::is_unsigned_v<T> && text.front() == '-') return std::nullopt;
  T value{};
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value, 10);
  if (error != std::errc() || stop != end) return std::nullopt;
  return value;
}

// The value of `text` as a T inside [min, max]; else InputError(source, field, "must be an integer in
// [min, max], got 'text'").
template <class T>
T integer_from_text(std::string_view text, const std::string& source, const std::string& field,
                    T min = std::numeric_limits<T>::min(), T max = std::numeric_limits<T>::max()) {
  const std::optional<T> value = integer_from_text<T>(text);
  if (!value || *value < min || *value > max) {
    throw InputError(source, field,
                     "must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                         "], got '" + std::string(text) + "'");
  }
  return *value;
}

}  // namespace naoloop::util
