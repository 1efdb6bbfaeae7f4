// Names that become one path component: robot ids, session ids, station ids.
//
// Ids arrive from the command line and over the wire and name folders of the station and the robot
// (sessions/<robot>/<session>, <archive>/<robot>/v000001.yaml), so an id like "../../etc" must never
// reach a path. A safe name is 1 to 64 characters of letters, digits, '-', '_' and '.', and is not
// "." or "..".
#pragma once

#include <string>

#include "platform/util/input_error.h"

namespace naoloop::util {

inline constexpr std::size_t kMaxNameLength = 64;

inline bool is_safe_name(const std::string& name) {
  if (name.empty() || name.size() > kMaxNameLength || name == "." || name == "..") return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                    c == '_' || c == '.';
    if (!ok) return false;
  }
  return true;
}

// Throws InputError(source, field, ...) unless `name` is safe.
inline void require_safe_name(const std::string& name, const std::string& source, const std::string& field) {
  if (!is_safe_name(name)) {
    throw InputError(source, field,
                     "'" + name + "' is not a safe name (1 to " + std::to_string(kMaxNameLength) +
                         " letters, digits, '-', '_' or '.'; not '.' or '..')");
  }
}

}  // namespace naoloop::util
