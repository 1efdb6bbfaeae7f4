// The registry of `naoloop` subcommands (command.h).
#include "command.h"

#include <map>
#include <string>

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
}

}  // namespace naoloop::cli
