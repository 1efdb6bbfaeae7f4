#include "platform/util/application.h"

#include "platform/util/cli_numbers.h"
#include "platform/util/exit_codes.h"
#include "platform/util/stop_on_signal.h"

namespace naoloop::util {

int run_service(const std::string& program, CLI::App& cli, int argc, char** argv,
                const ApplicationFactory& make) {
  add_number_checks(cli);  // NaN, infinity and out-of-range integers: exit 2, the flag named
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return report_parse_error(cli, e);
  }
  try {
    install_shutdown_handlers();  // a signal while the application is built stops it once built
    const std::unique_ptr<Application> app = make();
    const StopOnSignal on_signal([&app] { app->stop(); });
    app->run();
  } catch (...) {
    return report_error(program, std::current_exception());
  }
  return kExitOk;
}

}  // namespace naoloop::util
