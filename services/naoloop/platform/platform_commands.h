// The platform's commands: recordings, DDS tools, DDS Security, kinematics (README.md):
// add_platform_commands() adds every one to the naoloop app; each add_<name>_command() lives in its
// cmd_<name>.cpp.
#pragma once

#include <CLI/CLI.hpp>

namespace naoloop::cli {

// Adds this system's commands; each callback stores its exit code (command.h) in `exit_code`.
void add_platform_commands(CLI::App& app, int& exit_code);

void add_bag_command(CLI::App& app, int& exit_code);             // cmd_bag.cpp
void add_bench_dds_command(CLI::App& app, int& exit_code);       // cmd_bench_dds.cpp
void add_bench_dds_rows_command(CLI::App& app, int& exit_code);  // cmd_bench_dds.cpp
void add_echo_command(CLI::App& app, int& exit_code);            // cmd_echo.cpp
void add_fk_command(CLI::App& app, int& exit_code);              // cmd_fk.cpp
void add_record_command(CLI::App& app, int& exit_code);          // cmd_record.cpp
void add_replay_command(CLI::App& app, int& exit_code);          // cmd_replay.cpp
void add_security_command(CLI::App& app, int& exit_code);        // cmd_security.cpp
void add_topics_command(CLI::App& app, int& exit_code);          // cmd_topics.cpp
void add_view_command(CLI::App& app, int& exit_code);            // cmd_view.cpp

}  // namespace naoloop::cli
