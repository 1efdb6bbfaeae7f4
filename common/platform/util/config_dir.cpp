#include "platform/util/config_dir.h"

#include <cstdlib>

namespace naoloop::util {

std::string config_dir() {
  const char* dir = std::getenv("NAOLOOP_CONFIG_DIR");
  std::string result =
      (dir != nullptr && *dir != '\0') ? std::string(dir) : std::string(NAOLOOP_SOURCE_CONFIG_DIR);
  while (result.size() > 1 && result.back() == '/') result.pop_back();
  return result;
}

std::string config_path(const std::string& relative_path) { return config_dir() + "/" + relative_path; }

}  // namespace naoloop::util
