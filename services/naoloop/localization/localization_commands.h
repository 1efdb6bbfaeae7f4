// The localization system's commands (README.md): add_localization_commands() adds every one to the
// naoloop app; each add_<name>_command() lives in its cmd_<name>.cpp.
#pragma once

#include <CLI/CLI.hpp>

namespace naoloop::cli {

// Adds this system's commands; each callback stores its exit code (command.h) in `exit_code`.
void add_localization_commands(CLI::App& app, int& exit_code);

void add_bench_localization_command(CLI::App& app, int& exit_code);  // cmd_bench_localization.cpp
void add_bench_features_command(CLI::App& app, int& exit_code);      // cmd_bench_features.cpp

}  // namespace naoloop::cli
