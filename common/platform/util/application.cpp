#include "platform/util/application.h"

#include <atomic>
#include <chrono>
#include <thread>

#include "platform/util/cli_numbers.h"
#include "platform/util/exit_codes.h"
#include "platform/util/shutdown_signal.h"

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
    install_shutdown_handlers();
    const std::unique_ptr<Application> app = make();
    // Signal handlers may only set a flag; this thread turns the flag into stop().
    std::atomic<bool> finished{false};
    std::thread watcher([&] {
      while (!finished.load()) {
        if (wait_for_shutdown(std::chrono::milliseconds(50))) {
          app->stop();
          return;
        }
      }
    });
    try {
      app->run();
    } catch (...) {
      finished.store(true);
      watcher.join();
      throw;
    }
    finished.store(true);
    watcher.join();
  } catch (...) {
    return report_error(program, std::current_exception());
  }
  return kExitOk;
}

}  // namespace naoloop::util
