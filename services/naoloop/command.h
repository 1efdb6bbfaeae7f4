// One subcommand of the `naoloop` tool.
//
// Each subcommand lives in its own cmd_<name>.cpp and exposes one function that adds itself to the
// top-level CLI11 app. The callback stores its exit code in `exit_code`:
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

using AddCommandFn = void (*)(CLI::App& app, int& exit_code);

}  // namespace naoloop::cli

namespace naoloop::cli {

// Adds a subcommand to the registry at static-initialisation time; cmd_*.cpp files are compiled
// straight into the executable, so the registrars are always linked.
struct CommandRegistrar {
  CommandRegistrar(const char* name, AddCommandFn add);
};

}  // namespace naoloop::cli

#define NAOLOOP_REGISTER_COMMAND(name, add_fn) \
  static const ::naoloop::cli::CommandRegistrar naoloop_registrar_##name(#name, add_fn)

namespace naoloop::cli {

// The whole `naoloop` command tree: every registered command added to `app`, in name order, and
// every numeric option checked (util/cli_numbers.h). What main() parses, and what the tests walk.
void add_registered_commands(CLI::App& app, int& exit_code);

}  // namespace naoloop::cli
