// The team system's commands (README.md): add_team_commands() adds every one to the naoloop app;
// each add_<name>_command() lives in its cmd_<name>.cpp.
#pragma once

#include <CLI/CLI.hpp>

namespace naoloop::cli {

// Adds this system's commands; each callback stores its exit code (command.h) in `exit_code`.
void add_team_commands(CLI::App& app, int& exit_code);

void add_bench_team_command(CLI::App& app, int& exit_code);       // cmd_bench_team.cpp
void add_game_controller_command(CLI::App& app, int& exit_code);  // cmd_game_controller.cpp
void add_sim_team_command(CLI::App& app, int& exit_code);         // cmd_sim_team.cpp

}  // namespace naoloop::cli
