// Degrees and radians: the one conversion of the project. Libraries work in radians; degrees
// appear only in configuration, command lines and reports, converted at that boundary.
#pragma once

namespace naoloop::util {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kRadPerDeg = kPi / 180.0;

inline constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

}  // namespace naoloop::util
