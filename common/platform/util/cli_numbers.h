// Every numeric option of a command line takes only a value its type holds, checked while parsing.
//
// CLI11 turns "nan", "inf", "-inf" and "1e999" (beyond a double: infinity) into a double without a
// word, and checks an integer's range only against 64 bits: "-1" becomes 18446744073709551615 in a
// std::uint64_t or std::size_t, "99999999999999999999" the largest 64-bit value. Narrower integers it
// refuses itself ("70000" for a std::uint16_t: "Could not convert").
//
// add_number_checks() walks a CLI::App, its subcommands (hidden ones too) and their option groups, and
// puts in front of every other check of each option, by its CLI11 type name (get_type_name(): FLOAT,
// INT, UINT, also as the elements of vectors and tuples):
//   FLOAT  a finite number:                   "--push-n: must be a finite number, got nan"
//   INT    within 64 bits:       "--seed: must be an integer from -9223372036854775808 to
//                                 9223372036854775807, got 99999999999999999999"
//   UINT   not negative, within 64 bits:       "--count: must be a non-negative integer, got -1"
// A value that is no number at all is left to CLI11's own conversion ("Could not convert"). A refused
// value is a CLI::ValidationError, so the process exits 2 (util/exit_codes.h) with the flag named.
//
// Call it once, after every option is declared and before parse(): util::run_service() does for
// every service, cli::add_registered_commands() for `naoloop`. A float (not double) option is checked
// as a double: a value between FLT_MAX and DBL_MAX would still pass (the project declares none).
#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <string>

namespace naoloop::util {

struct NumberCheckCounts {
  std::size_t floating = 0;  // options with a FLOAT value (or element)
  std::size_t integer = 0;   // options with an INT or UINT value (or element)
};

// The checks, one per kind; each returns "" for a good value.
std::string finite_number_problem(const std::string& value);
std::string integer_problem(const std::string& value, bool is_unsigned);

// Adds the checks to every numeric option of `app` and below; the counts of options it checks.
// Calling it again on the same tree adds nothing twice.
NumberCheckCounts add_number_checks(CLI::App& app);

}  // namespace naoloop::util
