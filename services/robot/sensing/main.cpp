// naoloop-sensing: publishes a robot's joint and inertial state (see sensing_app.h).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "platform/dds/cli_options.h"
#include "platform/util/application.h"
#include "platform/util/cli_validators.h"
#include "platform/util/input_error.h"
#include "platform/util/realtime_priority.h"
#include "platform/util/shutdown_signal.h"
#include "robot/sensing/sensing_app.h"
#ifdef NAOLOOP_HAVE_PHYSICS
#include "robot/sensing/physics_backend.h"
#endif
#ifdef NAOLOOP_HAVE_LOLA
#include "robot/sensing/lola_backend.h"
#endif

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

#ifdef NAOLOOP_HAVE_PHYSICS
class PhysicsSensingService final : public naoloop::util::Application {
 public:
  PhysicsSensingService(const naoloop::dds::DdsOptions& dds_options,
                        const naoloop::sensing::PhysicsSensingConfig& config)
      : config_(config), sensing_(dds_options, config) {}

  void run() override {
    std::cerr << "naoloop-sensing: robot " << config_.robot_id << " (physics) publishing at "
              << config_.rate_hz << " Hz\n";
    const auto cycles = sensing_.run();
    std::cerr << "naoloop-sensing: stopped after " << cycles << " cycles\n";
  }
  void stop() override { naoloop::util::request_shutdown(); }

 private:
  naoloop::sensing::PhysicsSensingConfig config_;
  naoloop::sensing::PhysicsSensingApp sensing_;
};
#endif

#ifdef NAOLOOP_HAVE_LOLA
class LolaSensingService final : public naoloop::util::Application {
 public:
  LolaSensingService(const naoloop::dds::DdsOptions& dds_options,
                     const naoloop::sensing::LolaSensingConfig& config)
      : sensing_(dds_options, config) {}
  void run() override {
    const auto cycles = sensing_.run();
    std::cerr << "naoloop-sensing: stopped after " << cycles << " LoLA cycles\n";
  }
  void stop() override { naoloop::util::request_shutdown(); }

 private:
  naoloop::sensing::LolaSensingApp sensing_;
};
#endif

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"naoloop-sensing: publishes one NAO's joint and inertial state at the motion cycle rate"};
  naoloop::sensing::SensingConfig config;
  naoloop::dds::DdsFlags dds_flags;
  std::string backend = "sim";
  std::optional<double> rate_hz;
  std::string clock = "realtime";
  double floor_pitch_deg = 0.0;
  std::string loop_stats_out;
  int rt_priority = 0;
  std::vector<std::string> backends = {"sim"};
  std::string cameras = "sim";
#ifdef NAOLOOP_HAVE_PHYSICS
  backends.push_back("physics");
#endif
  std::string lola_socket = "/tmp/robocup";
#ifdef NAOLOOP_HAVE_LOLA
  backends.push_back("lola");
#endif
  auto* robot_option =
      app.add_option("--robot", config.robot_id,
                     "robot id, the key of every sample (e.g. nao-7); lola: the body id by default")
          ->check(naoloop::util::safe_name_validator());
  auto* socket_option = app.add_option("--lola-socket", lola_socket, "lola: LoLA's Unix socket");
  app.add_option(
         "--backend", backend,
         "robot backend: sim (the calibration template), physics (a MuJoCo NAO on a floor) or lola (a NAO "
         "V6 behind LoLA's socket)")
      ->check(CLI::IsMember(backends));
  app.add_option("--rate-hz", rate_hz, "motion cycle rate in Hz (sim: 100; physics: 83.3 as LoLA, or 100)")
      ->check(CLI::Range(1.0, 1000.0));
  auto* clock_option = app.add_option("--clock", clock,
                                      "physics: realtime (fixed-rate loop) or lockstep (each cycle waits for "
                                      "its command; reproducible from the seed)")
                           ->check(CLI::IsMember({"realtime", "lockstep"}));
  auto* pitch_option = app.add_option("--floor-pitch-deg", floor_pitch_deg,
                                      "physics: floor inclination about y (uphill along x)")
                           ->check(CLI::Range(-20.0, 20.0));
  auto* priority_option =
      app.add_option("--rt-priority", rt_priority,
                     "physics: run under SCHED_FIFO at this priority (1..99; 0: normal scheduling)")
          ->check(CLI::Range(0, 99));
  auto* stats_option = app.add_option("--loop-stats-out", loop_stats_out,
                                      "physics: write latency, missed cycles and jitter as JSON at exit");
  app.add_option("--seed", config.seed, "seed of the simulated robot (hidden offsets, noise)");
  app.add_option("--hidden", config.hidden_file,
                 "YAML file of the simulated robot's hidden parameters (offsets_deg)")
      ->check(CLI::ExistingFile);
  app.add_option(
      "--truth-out", config.truth_out,
      "test rig: write the hidden parameters (sim) or the ground truth summary (physics) to this file");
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
  // Cameras: rendered (sim) or the robot's own through V4L2 (v4l2_cameras.h).
  app.add_option(
         "--cameras", cameras,
         "sim (rendered images; none with --backend lola) or v4l2 (/dev/video-top and /dev/video-bottom)")
      ->check(CLI::IsMember({"sim", "v4l2"}));
  auto* cameras_config_option = app.add_option("--cameras-config", config.cameras_config,
                                               "v4l2: camera settings (default: config/robots/cameras.yaml)")
                                    ->check(CLI::ExistingFile);
  dds_flags.add_to(app);
  return naoloop::util::run_service(
      "naoloop-sensing", app, argc, argv, [&]() -> std::unique_ptr<naoloop::util::Application> {
        if (cameras_config_option->count() > 0 && cameras != "v4l2") {
          throw naoloop::util::InputError("--cameras-config", "", "only with --cameras v4l2");
        }
        config.cameras = cameras;
        const std::vector<std::string> backends_with_v4l2 = {"sim",
                                                             "lola"};  // the backends owning a V4l2Cameras
        if (cameras == "v4l2") {
          if (std::find(backends_with_v4l2.begin(), backends_with_v4l2.end(), backend) ==
              backends_with_v4l2.end()) {
            throw naoloop::util::InputError("--cameras", "",
                                            "v4l2 is not available with --backend " + backend);
          }
          for (const char* name :
               {"--image-rate-hz", "--image-width", "--image-height", "--image-encoding"}) {
            if (app.get_option(name)->count() > 0) {
              throw naoloop::util::InputError(name, "",
                                              "only with --cameras sim (v4l2: config/robots/cameras.yaml)");
            }
          }
        }
        if (backend != "lola" && robot_option->count() == 0) {
          throw naoloop::util::InputError("--robot", "", "is required with --backend " + backend);
        }
        if (backend != "lola" && socket_option->count() > 0) {
          throw naoloop::util::InputError("--lola-socket", "", "only with --backend lola");
        }
#ifdef NAOLOOP_HAVE_LOLA
        if (backend == "lola") {
          for (const auto* option : {clock_option, pitch_option, priority_option}) {
            if (option->count() > 0) {
              throw naoloop::util::InputError(option->get_name(), "", "not with --backend lola");
            }
          }
          naoloop::sensing::LolaSensingConfig lola;
          lola.robot_id = config.robot_id;
          lola.socket_path = lola_socket;
          lola.config_dir = config.config_dir;
          lola.duration_s = config.duration_s;
          lola.loop_stats_out = loop_stats_out;
          lola.duplicate_check_s = config.duplicate_check_s;
          lola.cameras = cameras;
          lola.cameras_config = config.cameras_config;
          return std::make_unique<LolaSensingService>(dds_flags.resolve(), lola);
        }
#endif
        if (backend == "sim") {
          for (const auto* option : {clock_option, pitch_option, stats_option, priority_option}) {
            if (option->count() > 0) {
              throw naoloop::util::InputError(option->get_name(), "", "only with --backend physics");
            }
          }
          if (rate_hz) config.rate_hz = *rate_hz;
          return std::make_unique<SensingService>(dds_flags.resolve(), config);
        }
#ifdef NAOLOOP_HAVE_PHYSICS
        naoloop::sensing::PhysicsSensingConfig physics;
        physics.robot_id = config.robot_id;
        physics.clock = clock == "lockstep" ? naoloop::sensing::LoopClock::kLockstep
                                            : naoloop::sensing::LoopClock::kRealtime;
        if (rate_hz) physics.rate_hz = *rate_hz;
        naoloop::sensing::physics_cycle_s(physics.rate_hz);  // a rate the physics can step: else exit 2
        physics.seed = config.seed;
        physics.floor_pitch_deg = floor_pitch_deg;
        physics.duration_s = config.duration_s;
        physics.truth_out = config.truth_out;
        physics.loop_stats_out = loop_stats_out;
        physics.duplicate_check_s = config.duplicate_check_s;
        if (const std::string why = naoloop::util::set_realtime_priority(rt_priority); !why.empty()) {
          std::cerr << "naoloop-sensing: " << why << "; normal scheduling\n";
        }
        return std::make_unique<PhysicsSensingService>(dds_flags.resolve(), physics);
#else
        throw naoloop::util::InputError("--backend", "", "this build has no physics backend");
#endif
      });
}
