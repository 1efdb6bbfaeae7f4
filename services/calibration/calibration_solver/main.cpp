// naoloop-calibration-solver: the station's solver service (see solver_app.h).
#include <CLI/CLI.hpp>
#include <memory>

#include "platform/dds/cli_options.h"
#include "platform/util/application.h"
#include "solver_app.h"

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
    return std::make_unique<naoloop::calibration_solver::SolverApp>(dds_flags.resolve(), config);
  });
}
