// The registry of `naoloop` subcommands (command.h).
#include "command.h"

#include <map>
#include <string>

#include "platform/util/cli_numbers.h"

namespace naoloop::cli {
namespace {

std::map<std::string, AddCommandFn>& registry() {
  static std::map<std::string, AddCommandFn> commands;
  return commands;
}

}  // namespace

CommandRegistrar::CommandRegistrar(const char* name, AddCommandFn add) { registry()[name] = add; }

void add_registered_commands(CLI::App& app, int& exit_code) {
  for (const auto& [name, add] : registry()) add(app, exit_code);
  util::add_number_checks(app);  // NaN, infinity and out-of-range integers: exit 2, the flag named
}

}  // namespace naoloop::cli
