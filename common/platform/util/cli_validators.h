// CLI11 validators for values the project checks the same way everywhere.
#pragma once

#include <CLI/CLI.hpp>

#include "platform/util/safe_name.h"

namespace naoloop::util {

// An id that names a folder (robot, session, station): see safe_name.h.
inline CLI::Validator safe_name_validator() {
  return CLI::Validator(
      [](const std::string& value) {
        return is_safe_name(value)
                   ? std::string()
                   : "'" + value + "' is not a safe id (1 to " + std::to_string(kMaxNameLength) +
                         " letters, digits, '-', '_' or '.'; not '.' or '..')";
      },
      "ID");
}

}  // namespace naoloop::util
