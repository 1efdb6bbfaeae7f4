// The robot's commands: the fake LoLA (README.md): add_robot_commands() adds every one to the naoloop app;
// each add_<name>_command() lives in its cmd_<name>.cpp.
#pragma once

#include <CLI/CLI.hpp>

namespace naoloop::cli {

// Adds this system's commands; each callback stores its exit code (command.h) in `exit_code`.
void add_robot_commands(CLI::App& app, int& exit_code);

void add_fake_lola_command(CLI::App& app, int& exit_code);  // cmd_fake_lola.cpp

}  // namespace naoloop::cli
