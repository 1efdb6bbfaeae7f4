// naoloop-field-features: the field's features in camera images, on the ground with their
// covariance (see feature_detection_app.h).
#include <CLI/CLI.hpp>
#include <memory>

#include "localization/feature_detection/feature_detection_app.h"
#include "platform/dds/cli_options.h"
#include "platform/util/application.h"

int main(int argc, char** argv) {
  CLI::App app{
      "naoloop-field-features: field lines, intersections, centre circle, penalty marks, goal posts "
      "and the ball in camera images, published on the ground with their covariance"};
  naoloop::feature_detection::FeatureDetectionConfig config;
  naoloop::dds::DdsFlags dds_flags;
  app.add_option("--robot", config.robot_id, "only this robot's images (default: every robot)");
  app.add_option("--field", config.field_file, "the field file (default: config/field/spl_field.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--percept-models", config.percept_models,
                 "the percept covariance models (default: config/localization/percept_models.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--cameras", config.camera_file,
                 "the camera intrinsics (default: config/cameras/nao_v6.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--duration-s", config.duration_s, "stop after this many seconds (0: until SIGINT/SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  dds_flags.add_to(app);
  return naoloop::util::run_service("naoloop-field-features", app, argc, argv, [&] {
    return std::make_unique<naoloop::feature_detection::FeatureDetectionApp>(dds_flags.resolve(), config);
  });
}
