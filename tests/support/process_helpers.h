// What the tests that start the project's programs share: running a command to its end and
// collecting its output and exit status, fresh scratch directories, and reading the files the
// programs write. Processes are util::ChildProcess: never left running when a test ends.
#pragma once

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "platform/util/child_process.h"

namespace naoloop::test {

// Longer than any command of a test runs: a command that hangs fails its test instead of stalling it.
constexpr std::chrono::milliseconds kCommandTimeout{600000};

enum class Stderr {
  kOutput,     // with stdout in the result's output, in the order written
  kDiscarded,  // thrown away (the output is stdout alone, e.g. JSON to parse)
  kInherited,  // the test's own stderr (shown in the test log)
};

struct CommandResult {
  int status = -1;     // exit status as from a shell (128 + signal if killed); -1 if it did not end in time
  std::string output;  // stdout (and stderr with Stderr::kOutput)
};

// Runs argv (no shell; argv[0] a path) to its end, stopping it after `timeout`.
CommandResult run_command(const std::vector<std::string>& argv,
                          std::chrono::milliseconds timeout = kCommandTimeout,
                          Stderr stderr_to = Stderr::kOutput);

// run_command() with stdout and stderr in `output` (when given); the exit status.
int run(const std::vector<std::string>& argv, std::string* output = nullptr);

// A command line run by /bin/sh, stdout and stderr in `output`; the exit status.
int run_shell(const std::string& command, std::string* output);

// temp/naoloop-<name>-<pid>, empty: whatever an earlier run left there is removed.
std::filesystem::path fresh_dir(const std::string& name);

// The whole file ("" if it cannot be read).
std::string read_text(const std::filesystem::path& path);

// The file's JSON; null if it cannot be read or is not JSON.
nlohmann::json read_json(const std::filesystem::path& path);

// True once the process catches SIGINT (its handler is installed: bit 2 of /proc's SigCgt mask);
// false if it ended first or `limit` passed.
bool catches_sigint(util::ChildProcess& process, std::chrono::seconds limit);

}  // namespace naoloop::test
