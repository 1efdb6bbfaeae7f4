// Numbers as text for people (reports, tables, figure labels), written once.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace naoloop::util {

// `value` with `digits` digits after the point, as printf "%.*f" (and std::fixed) writes it.
inline std::string format_fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", digits, value);
  return text;
}

// As format_fixed, "n/a" for NaN and infinities.
inline std::string format_fixed_or_na(double value, int digits) {
  return std::isfinite(value) ? format_fixed(value, digits) : "n/a";
}

// A right-aligned column of `width` characters: format_fixed, "-" for NaN and infinities.
inline std::string format_column(double value, int digits, int width) {
  std::string text = std::isfinite(value) ? format_fixed(value, digits) : "-";
  if (static_cast<int>(text.size()) < width)
    text.insert(0, static_cast<std::size_t>(width) - text.size(), ' ');
  return text;
}

}  // namespace naoloop::util
