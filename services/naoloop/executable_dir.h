// Where the project's executables are: beside the running `naoloop`.
#pragma once

#include <string>

namespace naoloop::cli {

std::string executable_dir();

}  // namespace naoloop::cli
