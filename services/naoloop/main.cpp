// naoloop: the user tool. One executable with subcommands, like git; each lives in cmd_<name>.cpp.
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>

#include "command.h"

namespace naoloop::cli {
namespace {

std::map<std::string, AddCommandFn>& registry() {
  static std::map<std::string, AddCommandFn> commands;
  return commands;
}

}  // namespace

CommandRegistrar::CommandRegistrar(const char* name, AddCommandFn add) { registry()[name] = add; }

}  // namespace naoloop::cli

int main(int argc, char** argv) {
  CLI::App app{"naoloop: NAO joint and camera calibration over DDS"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "naoloop 0.1.0");
  int exit_code = naoloop::cli::kOk;
  for (const auto& [name, add] : naoloop::cli::registry()) add(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : naoloop::cli::kBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "naoloop " << (app.get_subcommands().empty() ? "" : app.get_subcommands().front()->get_name())
              << ": " << e.what() << "\n";
    return naoloop::cli::kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "naoloop " << (app.get_subcommands().empty() ? "" : app.get_subcommands().front()->get_name())
              << ": " << e.what() << "\n";
    return naoloop::cli::kFailed;
  }
  return exit_code;
}
