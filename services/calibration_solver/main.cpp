// naoloop-calibration-solver: the station's solver service (see solver_app.h).
#include <CLI/CLI.hpp>
#include <iostream>

#include "dds/cli_options.h"
#include "solver_app.h"
#include "util/shutdown_signal.h"

int main(int argc, char** argv) {
  CLI::App app{"naoloop-calibration-solver: stores calibration samples, solves sessions, publishes offsets"};
  naoloop::station::SolverConfig config;
  naoloop::dds::DdsFlags dds_flags;
  app.add_option("--station-dir", config.station_dir, "sessions and offsets archive (default: ~/.naoloop/station)");
  app.add_option("--station-id", config.station_id, "identity written into every result");
  app.add_option("--settings", config.settings_file, "calibration settings YAML")->check(CLI::ExistingFile);
  app.add_option("--duration-s", config.duration_s, "stop after this many seconds (0: until SIGINT/SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  dds_flags.add_to(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    naoloop::util::install_shutdown_handlers();
    naoloop::station::SolverApp solver(dds_flags.resolve(), config);
    std::cerr << "naoloop-calibration-solver: ready\n";
    const auto solves = solver.run();
    std::cerr << "naoloop-calibration-solver: stopped after " << solves << " solves\n";
  } catch (const std::invalid_argument& e) {
    std::cerr << "naoloop-calibration-solver: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "naoloop-calibration-solver: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
