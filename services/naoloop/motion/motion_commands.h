// The motion system's commands (README.md): add_motion_commands() adds every one to the naoloop app;
// each add_<name>_command() lives in its cmd_<name>.cpp.
#pragma once

#include <CLI/CLI.hpp>

namespace naoloop::cli {

// Adds this system's commands; each callback stores its exit code (command.h) in `exit_code`.
void add_motion_commands(CLI::App& app, int& exit_code);

void add_bench_loop_command(CLI::App& app, int& exit_code);       // cmd_bench_loop.cpp
void add_raw_echo_command(CLI::App& app, int& exit_code);         // cmd_bench_loop.cpp
void add_bench_stability_command(CLI::App& app, int& exit_code);  // cmd_bench_stability.cpp
void add_bench_walk_command(CLI::App& app, int& exit_code);       // cmd_bench_walk.cpp
void add_demo_walk_command(CLI::App& app, int& exit_code);        // cmd_demo_walk.cpp
void add_physics_model_command(CLI::App& app, int& exit_code);    // cmd_physics_model.cpp
void add_push_command(CLI::App& app, int& exit_code);             // cmd_push.cpp
void add_sim_match_command(CLI::App& app, int& exit_code);        // cmd_sim_match.cpp
void add_sim_world_command(CLI::App& app, int& exit_code);        // cmd_sim_world.cpp
void add_tune_balance_command(CLI::App& app, int& exit_code);     // cmd_tune_balance.cpp

}  // namespace naoloop::cli
