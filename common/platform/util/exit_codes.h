// The one place where an error becomes an exit code (used by `naoloop` and by every service):
//
//   0  success (also --help and --version)
//   1  the work failed: no convergence, a peer that never answered, any error not of the kinds below
//   2  bad input: a file, a flag or a value (util::InputError; std::invalid_argument, the standard
//      kind it derives from; CLI11's parse errors)
//
// Boundaries turn library errors (yaml-cpp, OpenCV, nlohmann::json, std::stoi, map::at) into an
// InputError that names the file or flag; what still arrives here unconverted is a failure (exit 1).
#pragma once

#include <CLI/CLI.hpp>
#include <exception>
#include <string>

namespace naoloop::util {

enum ExitCode : int { kExitOk = 0, kExitFailed = 1, kExitBadInput = 2 };

// The exit code of an error, by its kind.
int exit_code_of(const std::exception_ptr& error);

// Prints "<program>: <message>" on stderr and returns exit_code_of(error).
int report_error(const std::string& program, const std::exception_ptr& error);

// A command-line parse error: CLI11 prints it (or the help); 0 for --help/--version, 2 otherwise.
int report_parse_error(const CLI::App& app, const CLI::ParseError& error);

}  // namespace naoloop::util
