// naoloop-calibration-solver: the station's solver service (see solver_app.h).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "platform/dds/cli_options.h"
#include "platform/util/application.h"
#include "platform/util/shutdown_signal.h"
#include "solver_app.h"

namespace {

class SolverService final : public naoloop::util::Application {
 public:
  SolverService(const naoloop::dds::DdsOptions& dds_options,
                const naoloop::calibration_solver::SolverConfig& config)
      : solver_(dds_options, config) {}

  void run() override {
    std::cerr << "naoloop-calibration-solver: ready\n";
    const auto solves = solver_.run();
    std::cerr << "naoloop-calibration-solver: stopped after " << solves << " solves\n";
  }
  void stop() override { naoloop::util::request_shutdown(); }

 private:
  naoloop::calibration_solver::SolverApp solver_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"naoloop-calibration-solver: stores calibration samples, solves sessions, publishes offsets"};
  naoloop::calibration_solver::SolverConfig config;
  naoloop::dds::DdsFlags dds_flags;
  app.add_option("--station-dir", config.station_dir,
                 "sessions and offsets archive (default: ~/.naoloop/station)");
  app.add_option("--station-id", config.station_id, "identity written into every result");
  app.add_option("--settings", config.settings_file, "calibration settings YAML")->check(CLI::ExistingFile);
  app.add_option("--duration-s", config.duration_s, "stop after this many seconds (0: until SIGINT/SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  dds_flags.add_to(app);
  return naoloop::util::run_service("naoloop-calibration-solver", app, argc, argv, [&] {
    return std::make_unique<SolverService>(dds_flags.resolve(), config);
  });
}
