#include "platform/launch/executable_dir.h"

#include <filesystem>

namespace naoloop::launch {

std::string executable_dir() {
  return std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
}

}  // namespace naoloop::launch
