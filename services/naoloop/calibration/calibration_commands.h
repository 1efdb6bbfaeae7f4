// The calibration system's commands (README.md): add_calibration_commands() adds every one to the naoloop
// app; each add_<name>_command() lives in its cmd_<name>.cpp.
#pragma once

#include <CLI/CLI.hpp>

namespace naoloop::cli {

// Adds this system's commands; each callback stores its exit code (command.h) in `exit_code`.
void add_calibration_commands(CLI::App& app, int& exit_code);

void add_bench_accuracy_command(CLI::App& app, int& exit_code);  // cmd_bench_accuracy.cpp
void add_calibrate_command(CLI::App& app, int& exit_code);       // cmd_calibrate.cpp
void add_demo_command(CLI::App& app, int& exit_code);            // cmd_demo.cpp
void add_detect_command(CLI::App& app, int& exit_code);          // cmd_detect.cpp
void add_render_command(CLI::App& app, int& exit_code);          // cmd_detect.cpp
void add_observe_command(CLI::App& app, int& exit_code);         // cmd_observe.cpp
void add_offsets_command(CLI::App& app, int& exit_code);         // cmd_offsets.cpp
void add_plan_poses_command(CLI::App& app, int& exit_code);      // cmd_plan_poses.cpp
void add_sim_render_command(CLI::App& app, int& exit_code);      // cmd_sim_render.cpp
void add_solve_command(CLI::App& app, int& exit_code);           // cmd_solve.cpp

}  // namespace naoloop::cli
