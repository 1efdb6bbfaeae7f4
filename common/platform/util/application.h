// A long-running process (a service) as Fast DDS's own examples shape it: one object built from the
// parsed command line (its constructor creates what it needs and throws on failure), run() does the
// work until stop() or its own end, stop() is called from another thread (SIGINT, SIGTERM). Each
// application owns its stop signal (util::StopSignal, stop_signal.h): two applications in one
// process are stopped one by one.
//
// run_service() is the whole main() of every service:
//   check every numeric flag (util/cli_numbers.h) -> parse the command line -> build the application
//   -> run it, SIGINT/SIGTERM mapped to stop() (util::StopOnSignal) -> the exit code of util/exit_codes.h (0
//   done, 1 failed, 2 bad input or bad usage).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>

namespace naoloop::util {

class Application {
 public:
  virtual ~Application() = default;
  // Works until stop() (or a limit of its own). Throws on failure.
  virtual void run() = 0;
  // Makes run() return soon; safe to call from another thread, more than once.
  virtual void stop() = 0;
};

using ApplicationFactory = std::function<std::unique_ptr<Application>()>;

// `program` prefixes every error message; `make` is called after `cli` has parsed argc/argv.
int run_service(const std::string& program, CLI::App& cli, int argc, char** argv,
                const ApplicationFactory& make);

}  // namespace naoloop::util
