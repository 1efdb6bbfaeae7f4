// The `naoloop` command tree: one command library per system (<system>/<system>_commands.h), each
// command in its cmd_<name>.cpp with one add_<name>_command(app, exit_code).
//
// A command's callback stores its exit code in `exit_code`:
//   0 success, 1 the work failed (e.g. not converged, not found), 2 bad usage or bad input.
// Errors at the boundary are exceptions caught in main() and mapped to these codes by their kind in
// one place (util/exit_codes.h, shared with the services), printed as "naoloop <cmd>: <message>".
#pragma once

#include <CLI/CLI.hpp>

#include "platform/util/exit_codes.h"

namespace naoloop::cli {

enum ExitCode : int {
  kOk = util::kExitOk,
  kFailed = util::kExitFailed,
  kBadInput = util::kExitBadInput,
  kInterrupted = 130
};

// Every system's commands added to `app` (add_platform_commands, add_robot_commands,
// add_calibration_commands, add_motion_commands, add_team_commands, add_localization_commands), listed in
// name order, and every numeric option checked (util/cli_numbers.h). What main() parses, and what the tests
// walk.
void add_all_commands(CLI::App& app, int& exit_code);

}  // namespace naoloop::cli
