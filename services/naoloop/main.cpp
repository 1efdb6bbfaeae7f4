// naoloop: the user tool. One executable with subcommands, like git; one command library per system
// (README.md), each command in its <system>/cmd_<name>.cpp.
#include <exception>
#include <string>

#include "command.h"
#include "platform/util/exit_codes.h"

int main(int argc, char** argv) {
  CLI::App app{"naoloop: NAO joint and camera calibration over DDS"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "naoloop 0.1.0");
  int exit_code = naoloop::cli::kOk;
  naoloop::cli::add_all_commands(app, exit_code);
  try {
    app.parse(argc, argv);  // runs the chosen subcommand's callback
  } catch (const CLI::ParseError& e) {
    return naoloop::util::report_parse_error(app, e);
  } catch (...) {
    const std::string command =
        app.get_subcommands().empty() ? "" : " " + app.get_subcommands().front()->get_name();
    return naoloop::util::report_error("naoloop" + command, std::current_exception());
  }
  return exit_code;
}
