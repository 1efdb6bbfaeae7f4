// naoloop-sensing: publishes a robot's joint and inertial state (see sensing_app.h).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "dds/cli_options.h"
#include "sensing/sensing_app.h"
#include "util/application.h"
#include "util/cli_validators.h"
#include "util/shutdown_signal.h"

namespace {

class SensingService final : public naoloop::util::Application {
 public:
  SensingService(const naoloop::dds::DdsOptions& dds_options, const naoloop::sensing::SensingConfig& config)
      : config_(config), sensing_(dds_options, config) {}

  void run() override {
    std::cerr << "naoloop-sensing: robot " << config_.robot_id << " publishing at " << config_.rate_hz
              << " Hz\n";
    const auto cycles = sensing_.run();
    std::cerr << "naoloop-sensing: stopped after " << cycles << " cycles\n";
  }
  void stop() override { naoloop::util::request_shutdown(); }

 private:
  naoloop::sensing::SensingConfig config_;
  naoloop::sensing::SensingApp sensing_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"naoloop-sensing: publishes one NAO's joint and inertial state at the motion cycle rate"};
  naoloop::sensing::SensingConfig config;
  naoloop::dds::DdsFlags dds_flags;
  std::string backend = "sim";
  app.add_option("--robot", config.robot_id, "robot id, the key of every sample (e.g. nao-7)")
      ->required()
      ->check(naoloop::util::safe_name_validator());
  app.add_option("--backend", backend, "robot backend")->check(CLI::IsMember({"sim"}));
  app.add_option("--rate-hz", config.rate_hz, "motion cycle rate in Hz")->check(CLI::Range(1.0, 1000.0));
  app.add_option("--seed", config.seed, "seed of the simulated robot (hidden offsets, noise)");
  app.add_option("--hidden", config.hidden_file,
                 "YAML file of the simulated robot's hidden parameters (offsets_deg)")
      ->check(CLI::ExistingFile);
  app.add_option("--truth-out", config.truth_out, "test rig: write the hidden parameters to this file");
  app.add_option("--image-rate-hz", config.image_rate_hz, "camera images per second per camera (0: none)")
      ->check(CLI::Range(0.0, 60.0));
  app.add_option("--image-width", config.image_width_px, "image width in pixels")
      ->check(CLI::IsMember({320, 640, 1280}));
  app.add_option("--image-height", config.image_height_px, "image height in pixels")
      ->check(CLI::IsMember({240, 480, 960}));
  app.add_option("--image-encoding", config.image_encoding,
                 "yuv422 (as the NAO), bgr8 or jpeg (network links)")
      ->check(CLI::IsMember({"yuv422", "bgr8", "jpeg"}));
  app.add_option("--backlash-deg", config.backlash_deg,
                 "simulated joint backlash, hysteresis half-width in degrees")
      ->check(CLI::Range(0.0, 2.0));
  app.add_option("--duration-s", config.duration_s,
                 "stop after this many seconds (0: run until SIGINT/SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--config-dir", config.config_dir,
                 "where the robot stores its offsets (default: $HOME/.naoloop/robot/<robot>)");
  dds_flags.add_to(app);
  return naoloop::util::run_service("naoloop-sensing", app, argc, argv, [&] {
    return std::make_unique<SensingService>(dds_flags.resolve(), config);
  });
}
