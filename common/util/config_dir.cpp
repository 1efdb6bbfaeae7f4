#include "util/config_dir.h"

#include <cstdlib>

namespace naoloop::util {

std::string config_dir() {
  const char* dir = std::getenv("NAOLOOP_CONFIG_DIR");
  if (dir != nullptr && *dir != '\0') return dir;
  return NAOLOOP_CONFIG_DIR;
}

}  // namespace naoloop::util
