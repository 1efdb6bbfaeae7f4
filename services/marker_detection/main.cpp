// naoloop-marker-detection: finds the marker board's corners in camera images (see marker_detection_app.h).
#include <CLI/CLI.hpp>
#include <iostream>

#include "dds/cli_options.h"
#include "marker_detection/marker_detection_app.h"
#include "util/shutdown_signal.h"

int main(int argc, char** argv) {
  CLI::App app{"naoloop-marker-detection: finds the calibration board's corners in camera images"};
  naoloop::marker_detection::MarkerDetectionConfig config;
  naoloop::dds::DdsFlags dds_flags;
  app.add_option("--board", config.board_file, "marker board file (default: config/markers/default_board.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--robot", config.robot_id, "only this robot's images (default: every robot)");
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
    naoloop::marker_detection::MarkerDetectionApp detection(dds_flags.resolve(), config);
    std::cerr << "naoloop-marker-detection: waiting for camera images\n";
    const auto processed = detection.run();
    std::cerr << "naoloop-marker-detection: stopped after " << processed << " images\n";
  } catch (const std::invalid_argument& e) {
    std::cerr << "naoloop-marker-detection: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "naoloop-marker-detection: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
