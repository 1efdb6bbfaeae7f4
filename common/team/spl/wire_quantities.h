// The fixed-point encodings the team messages share (team_message.h, claims/claims_message.h):
// field positions in int16 millimetres, headings in int16 units of 1e-4 rad, and non-negative
// figures in saturating unsigned units. Encoding saturates at the limits; decoding checks them.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace naoloop::spl {

inline constexpr int kMaxX_mm = 7000;    // |x| on the field frame of team/core/team_state.h
inline constexpr int kMaxY_mm = 5000;    // |y|
inline constexpr int kMaxTheta = 31416;  // |theta| in 1e-4 rad

// `value` in units of 1/scale, saturated to [-limit, limit]; NaN and infinities: 0.
inline std::int16_t quantise(double value, double scale, int limit) {
  if (!std::isfinite(value)) return 0;
  const double q = std::round(value * scale);
  return static_cast<std::int16_t>(std::clamp(q, -static_cast<double>(limit), static_cast<double>(limit)));
}

// A non-negative value in units of 1/scale, saturated at `max` (NaN and +inf: max; negative: 0).
inline unsigned quantise_unsigned(double value, double scale, unsigned max) {
  if (std::isnan(value)) return max;
  if (value <= 0) return 0;
  return static_cast<unsigned>(std::min(static_cast<double>(max), std::round(value * scale)));
}

// An angle in [-pi, pi) (rad); not finite: 0.
inline double wrap_angle_rad(double a) {
  constexpr double kPi = 3.14159265358979323846;
  if (!std::isfinite(a)) return 0.0;
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0) a += 2.0 * kPi;
  return a - kPi;
}

}  // namespace naoloop::spl
