// naoloop-sensing: publishes a robot's joint and inertial state (see sensing_app.h). The command
// line fills the one SensingConfig (sensing_config.h) in three phases: the options, the checks of
// which options go with which backend, then the application.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "platform/dds/cli_options.h"
#include "platform/util/application.h"
#include "platform/util/cli_validators.h"
#include "platform/util/input_error.h"
#include "platform/util/realtime_priority.h"
#include "robot/sensing/robot_backend.h"
#include "robot/sensing/sensing_app.h"

namespace {

using naoloop::sensing::SensingConfig;
using naoloop::util::InputError;

// What the command line gives beyond the SensingConfig, and the options whose presence is checked.
struct SensingFlags {
  SensingConfig config;
  naoloop::dds::DdsFlags dds;
  double rate_hz = 0.0;
  std::string clock = "realtime";
  int rt_priority = 0;
  std::vector<double> field_start{-3.0, 0.0, 0.0};  // physics.field_start
  CLI::Option* robot = nullptr;
  CLI::Option* socket = nullptr;
  CLI::Option* command_wait = nullptr;
  double command_wait_ms = 6.0;
  CLI::Option* rate = nullptr;
  CLI::Option* clock_option = nullptr;
  CLI::Option* pitch = nullptr;
  CLI::Option* priority = nullptr;
  CLI::Option* stats = nullptr;
  CLI::Option* cameras_config = nullptr;
};

// Phase 1a: the robot and its backend (in --help's order, as before).
void add_robot_options(CLI::App& app, SensingFlags& f) {
  SensingConfig& c = f.config;
  f.robot = app.add_option("--robot", c.robot_id,
                           "robot id, the key of every sample (e.g. nao-7); lola: the body id by default")
                ->check(naoloop::util::safe_name_validator());
  f.socket = app.add_option("--lola-socket", c.lola.socket_path, "lola: LoLA's Unix socket");
  f.command_wait = app.add_option("--lola-command-wait-ms", f.command_wait_ms,
                                  "lola: how long a frame's answer waits for the joint command of that frame "
                                  "(0: answer at once with the newest)")
                       ->check(CLI::Range(0.0, 11.0));
  app.add_option(
         "--backend", c.backend,
         "robot backend: sim (the calibration template), physics (a MuJoCo NAO on a floor) or lola (a NAO "
         "V6 behind LoLA's socket)")
      ->check(CLI::IsMember(naoloop::sensing::robot_backend_names()));
  f.rate = app.add_option("--rate-hz", f.rate_hz,
                          "motion cycle rate in Hz (sim: 100; physics: 83.3 as LoLA, or 100)")
               ->check(CLI::Range(1.0, 1000.0));
}

// Phase 1b: the physics backend's loop.
void add_physics_options(CLI::App& app, SensingFlags& f) {
  f.clock_option = app.add_option("--clock", f.clock,
                                  "physics: realtime (fixed-rate loop) or lockstep (each cycle waits for "
                                  "its command; reproducible from the seed)")
                       ->check(CLI::IsMember({"realtime", "lockstep"}));
  f.pitch = app.add_option("--floor-pitch-deg", f.config.physics.floor_pitch_deg,
                           "physics: floor inclination about y (uphill along x)")
                ->check(CLI::Range(-20.0, 20.0));
  f.priority = app.add_option("--rt-priority", f.rt_priority,
                              "physics: run under SCHED_FIFO at this priority (1..99; 0: normal scheduling)")
                   ->check(CLI::Range(0, 99));
  f.stats = app.add_option("--loop-stats-out", f.config.loop_stats_out,
                           "physics: write latency, missed cycles and jitter as JSON at exit");
  app.add_option("--field-image-rate-hz", f.config.physics.field_image_rate_hz,
                 "physics: camera images of the SPL field per second per camera (0: none; --image-width, "
                 "--image-height, --image-encoding apply)")
      ->check(CLI::Range(0.0, 30.0));
  app.add_option("--field-start", f.field_start,
                 "physics: where the robot starts on the field: x_m y_m theta_rad (field frame)")
      ->expected(3)
      ->check(CLI::Range(-10.0, 10.0));
}

// Phase 1c: the simulated robot and its rendered cameras.
void add_sim_options(CLI::App& app, SensingFlags& f) {
  SensingConfig& c = f.config;
  app.add_option("--seed", c.seed, "seed of the simulated robot (hidden offsets, noise)");
  app.add_option("--hidden", c.sim.hidden_file,
                 "YAML file of the simulated robot's hidden parameters (offsets_deg)")
      ->check(CLI::ExistingFile);
  app.add_option(
      "--truth-out", c.truth_out,
      "test rig: write the hidden parameters (sim) or the ground truth summary (physics) to this file");
  app.add_option("--image-rate-hz", c.sim.image_rate_hz, "camera images per second per camera (0: none)")
      ->check(CLI::Range(0.0, 60.0));
  app.add_option("--image-width", c.sim.image_width_px, "image width in pixels")
      ->check(CLI::IsMember({320, 640, 1280}));
  app.add_option("--image-height", c.sim.image_height_px, "image height in pixels")
      ->check(CLI::IsMember({240, 480, 960}));
  app.add_option("--image-encoding", c.sim.image_encoding,
                 "yuv422 (as the NAO), bgr8 or jpeg (network links)")
      ->check(CLI::IsMember({"yuv422", "bgr8", "jpeg"}));
  app.add_option("--backlash-deg", c.sim.backlash_deg,
                 "simulated joint backlash, hysteresis half-width in degrees")
      ->check(CLI::Range(0.0, 2.0));
}

// Phase 1d: how long, where the offsets are kept, and the cameras: rendered (sim) or the robot's
// own through V4L2 (v4l2_cameras.h).
void add_run_options(CLI::App& app, SensingFlags& f) {
  SensingConfig& c = f.config;
  app.add_option("--duration-s", c.duration_s, "stop after this many seconds (0: run until SIGINT/SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--config-dir", c.config_dir,
                 "where the robot stores its offsets (default: $HOME/.naoloop/robot/<robot>)");
  app.add_option(
         "--cameras", c.cameras,
         "sim (rendered images; none with --backend lola) or v4l2 (/dev/video-top and /dev/video-bottom)")
      ->check(CLI::IsMember({"sim", "v4l2"}));
  f.cameras_config = app.add_option("--cameras-config", c.cameras_config,
                                    "v4l2: camera settings (default: config/robots/cameras.yaml)")
                         ->check(CLI::ExistingFile);
}

// Phase 2a: --cameras v4l2 only with a backend that owns a V4l2Cameras, and without --image-*.
void check_camera_options(const CLI::App& app, const SensingFlags& f) {
  const SensingConfig& c = f.config;
  if (f.cameras_config->count() > 0 && c.cameras != "v4l2") {
    throw InputError("--cameras-config", "", "only with --cameras v4l2");
  }
  if (c.cameras != "v4l2") return;
  const std::vector<std::string> backends_with_v4l2 = {"sim", "lola"};
  if (std::find(backends_with_v4l2.begin(), backends_with_v4l2.end(), c.backend) ==
      backends_with_v4l2.end()) {
    throw InputError("--cameras", "", "v4l2 is not available with --backend " + c.backend);
  }
  for (const char* name : {"--image-rate-hz", "--image-width", "--image-height", "--image-encoding"}) {
    if (app.get_option(name)->count() > 0) {
      throw InputError(name, "", "only with --cameras sim (v4l2: config/robots/cameras.yaml)");
    }
  }
}

// Phase 2b: each backend's own options only with that backend.
void check_backend_options(const SensingFlags& f) {
  const std::string& backend = f.config.backend;
  if (backend != "lola" && f.robot->count() == 0) {
    throw InputError("--robot", "", "is required with --backend " + backend);
  }
  if (backend != "lola" && f.socket->count() > 0)
    throw InputError("--lola-socket", "", "only with --backend lola");
  if (backend != "lola" && f.command_wait->count() > 0)
    throw InputError("--lola-command-wait-ms", "", "only with --backend lola");
  if (backend == "lola") {
    for (const auto* option : {f.clock_option, f.pitch, f.priority}) {
      if (option->count() > 0) throw InputError(option->get_name(), "", "not with --backend lola");
    }
  }
  if (backend == "sim") {
    for (const auto* option : {f.clock_option, f.pitch, f.stats, f.priority}) {
      if (option->count() > 0) throw InputError(option->get_name(), "", "only with --backend physics");
    }
  }
}

// Phase 3: the configuration the application runs; physics asks for its scheduling here.
SensingConfig resolved(SensingFlags& f) {
  SensingConfig config = f.config;
  if (config.backend != "lola" && f.rate->count() > 0) config.rate_hz = f.rate_hz;
  config.lola.command_wait_s = 1e-3 * f.command_wait_ms;
  std::copy(f.field_start.begin(), f.field_start.end(), config.physics.field_start.begin());
  config.physics.clock =
      f.clock == "lockstep" ? naoloop::sensing::LoopClock::kLockstep : naoloop::sensing::LoopClock::kRealtime;
  naoloop::sensing::check_robot_backend(config);  // before the priority: a bad rate exits 2 first
  if (config.backend == "physics") {
    if (const std::string why = naoloop::util::set_realtime_priority(f.rt_priority); !why.empty()) {
      std::cerr << "naoloop-sensing: " << why << "; normal scheduling\n";
    }
  }
  return config;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"naoloop-sensing: publishes one NAO's joint and inertial state at the motion cycle rate"};
  SensingFlags flags;
  add_robot_options(app, flags);
  add_physics_options(app, flags);
  add_sim_options(app, flags);
  add_run_options(app, flags);
  flags.dds.add_to(app);
  return naoloop::util::run_service("naoloop-sensing", app, argc, argv, [&] {
    check_camera_options(app, flags);
    check_backend_options(flags);
    return std::make_unique<naoloop::sensing::SensingApp>(flags.dds.resolve(), resolved(flags));
  });
}
