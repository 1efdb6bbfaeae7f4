// Where the project's config/ directory is: $NAOLOOP_CONFIG_DIR if set, else the source tree's.
#pragma once

#include <string>

namespace naoloop::util {

std::string config_dir();

}  // namespace naoloop::util
