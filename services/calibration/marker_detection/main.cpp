// naoloop-marker-detection: finds the marker board's corners in camera images (see marker_detection_app.h).
#include <CLI/CLI.hpp>
#include <memory>

#include "calibration/marker_detection/marker_detection_app.h"
#include "platform/dds/cli_options.h"
#include "platform/util/application.h"

int main(int argc, char** argv) {
  CLI::App app{"naoloop-marker-detection: finds the calibration board's corners in camera images"};
  naoloop::marker_detection::MarkerDetectionConfig config;
  naoloop::dds::DdsFlags dds_flags;
  app.add_option("--board", config.board_file,
                 "marker board file (default: config/markers/default_board.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--robot", config.robot_id, "only this robot's images (default: every robot)");
  app.add_option("--duration-s", config.duration_s, "stop after this many seconds (0: until SIGINT/SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  dds_flags.add_to(app);
  return naoloop::util::run_service("naoloop-marker-detection", app, argc, argv, [&] {
    return std::make_unique<naoloop::marker_detection::MarkerDetectionApp>(dds_flags.resolve(), config);
  });
}
