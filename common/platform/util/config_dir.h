// One way to find configuration: every file of config/ is located through here.
//
// The config/ directory is $NAOLOOP_CONFIG_DIR when set (non-empty), else the source tree's config/
// (the only compile-time path of the project, known to config_dir.cpp alone). Every loader's default
// file is config_path("<folder>/<file>"), so the variable moves the DDS profiles, the robot model,
// the cameras, the board, the poses and every settings file together.
#pragma once

#include <string>

namespace naoloop::util {

// The config/ directory, without a trailing '/'.
std::string config_dir();

// A file of the config/ directory: config_path("robots/nao.urdf").
std::string config_path(const std::string& relative_path);

}  // namespace naoloop::util
