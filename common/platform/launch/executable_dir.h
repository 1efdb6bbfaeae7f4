// Where the project's executables are: beside the running program (naoloop and the services are
// built into one bin/ directory).
#pragma once

#include <string>

namespace naoloop::launch {

std::string executable_dir();

}  // namespace naoloop::launch
