// An integer field of a JSON document, checked against the type it is read into.
//
// nlohmann's get<T>() static_casts whatever number it holds: 4294967297 read as an int is 1, -3
// read as a std::uint32_t is 4294967293, 3.7 is 3 and 1e12 is whatever the cast makes of it.
// json_integer<T>() takes only a JSON integer (not a float, not a boolean, not text) inside both
// std::numeric_limits<T> and the caller's [min, max], and otherwise throws
// util::InputError(source, field, "must be an integer in [1, 2147483647], got 4294967297"),
// the words of config::Fields::integer for YAML.
#pragma once

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>

#include "platform/util/input_error.h"

namespace naoloop::config {
namespace detail {

// a < b for integers of any signedness, without the usual conversions (-1 < 0u is true here).
template <class A, class B>
constexpr bool integer_less(A a, B b) {
  if constexpr (std::is_signed_v<A> == std::is_signed_v<B>) {
    return a < b;
  } else if constexpr (std::is_signed_v<A>) {
    return a < 0 || static_cast<std::make_unsigned_t<A>>(a) < b;
  } else {
    return b >= 0 && a < static_cast<std::make_unsigned_t<B>>(b);
  }
}

}  // namespace detail

template <class T>
T json_integer(const nlohmann::json& value, const std::string& source, const std::string& field,
               T min = std::numeric_limits<T>::min(), T max = std::numeric_limits<T>::max()) {
  static_assert(std::is_integral_v<T> && !std::is_same_v<T, bool>, "an integer type");
  const auto inside = [&](auto v) { return !detail::integer_less(v, min) && !detail::integer_less(max, v); };
  // nlohmann holds an integer as std::uint64_t or std::int64_t; either is compared exactly.
  if (value.is_number_unsigned()) {
    const auto v = value.get<std::uint64_t>();
    if (inside(v)) return static_cast<T>(v);
  } else if (value.is_number_integer()) {
    const auto v = value.get<std::int64_t>();
    if (inside(v)) return static_cast<T>(v);
  }
  const std::string shown = value.is_primitive() ? value.dump() : "";
  throw util::InputError(source, field,
                         "must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                             "], got " + (!shown.empty() && shown.size() <= 40 ? shown : value.type_name()));
}

}  // namespace naoloop::config
