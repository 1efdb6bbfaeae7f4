// naoloop sim-world: one MuJoCo world of N NAOs and the ball, each robot behind its own LoLA socket,
// in lockstep (common/motion/match_world).
//
//   naoloop sim-world --lola-dir DIR [--robots N] [--opponents none|static|walking] [--seed S] [--cycles N]
//                     [--real-time] [--answer-timeout-cycles K] [--wait-for-robots-s S]
//                     [--progress-every-s S] [--stats-out FILE] [--images-out DIR]
//                     [--image-rate-hz R [--image-width W --image-height H] [DDS flags]]
// Robot k (1..N) is served on DIR/robot<k>.sock with the body id P000000000000000SIM<k>; run each
// robot's software on its socket (naoloop-sensing --backend lola --lola-socket DIR/robot1.sock).
// Prints a progress line every --progress-every-s simulated seconds and, at the end, the run's
// figures (cycles, simulated and wall time, real-time factor) and every robot's cycle counts.
// --images-out DIR: at the end, what each robot's two cameras see (match_world/world_cameras.h), as
// DIR/robot<k>_top.png and DIR/robot<k>_bottom.png (640 x 480).
// --image-rate-hz R: every 1/R simulated seconds, each robot's two camera images on
// naoloop/camera_image under its robot id nao-<k> (match_sim/world_image_publisher.h), on the DDS
// domain of the DDS flags.
#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "command.h"
#include "motion/match_sim/world_image_publisher.h"
#include "motion/match_world/match_world.h"
#include "motion/match_world/world_cameras.h"
#include "motion/match_world/world_lola_server.h"
#include "motion_commands.h"
#include "platform/dds/cli_options.h"
#include "platform/dds/participant.h"
#include "platform/plot/plot.h"
#include "platform/util/input_error.h"
#include "platform/util/stop_on_signal.h"

namespace naoloop::cli {
namespace {

struct SimWorldOptions {
  int robots = 3;
  std::string opponents = "none";
  std::uint64_t seed = 1;
  double progress_every_s = 1.0;
  std::string images_out;
  double image_rate_hz = 0.0;  // 0: no images on DDS
  match_sim::WorldImageConfig images;
  dds::DdsFlags dds;
  match_world::WorldServerConfig server;
};

void make_directory(const std::string& dir, const char* option = "--lola-dir") {
  struct stat info {};
  if ((::mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST) || ::stat(dir.c_str(), &info) != 0 ||
      !S_ISDIR(info.st_mode)) {
    throw util::InputError(option, "", "cannot create the directory '" + dir + "'");
  }
}

match_world::MatchWorldConfig world_config(const SimWorldOptions& o) {
  match_world::MatchWorldConfig config;
  config.robots = match_world::kickoff_poses(o.robots);
  config.opponents = match_world::opponents_from_name(o.opponents, "--opponents");
  config.physics.seed = o.seed;
  return config;
}

void report(const match_world::WorldServerResult& r) {
  std::cout << "sim-world: " << r.cycles << " cycles, " << r.simulated_s << " s simulated in " << r.wall_s
            << " s wall: " << r.simulated_s / std::max(r.wall_s, 1e-9) << " x real time, "
            << r.wall_s / std::max<double>(1.0, static_cast<double>(r.cycles)) * 1e3 << " ms per cycle\n";
  for (std::size_t k = 0; k < r.robots.size(); ++k) {
    const fakes::FakeLolaCounts& c = r.robots[k];
    std::cout << "  robot " << k + 1 << ": " << c.cycles << " frames, " << c.answered << " answered, "
              << c.missed << " missed, " << c.before_first_answer << " before the first answer, "
              << c.malformed << " malformed, " << c.clients << " clients\n";
  }
}

void write_images(const match_world::MatchWorld& world, const std::string& dir) {
  const match_world::WorldCameras cameras(world, 640, 480);
  const match_world::WorldTruth truth = world.truth();
  for (int k = 0; k < world.robot_count(); ++k) {
    for (const kinematics::CameraId camera : {kinematics::CameraId::kTop, kinematics::CameraId::kBottom}) {
      const std::string path = dir + "/robot" + std::to_string(k + 1) +
                               (camera == kinematics::CameraId::kTop ? "_top.png" : "_bottom.png");
      plot::write_png(path, cameras.render(truth, k, camera, world.cycle()).bgr);
    }
  }
  std::cout << "sim-world: the robots' camera images in " << dir << "\n";
}

int run_sim_world(SimWorldOptions& o) {
  make_directory(o.server.lola_dir);
  if (!o.images_out.empty()) make_directory(o.images_out, "--images-out");
  match_world::validate(o.server, o.robots);
  util::StopSignal stop;
  const util::StopOnSignal stop_on_signal(stop);  // SIGINT/SIGTERM end the run after the cycle
  match_world::MatchWorld world(world_config(o));
  std::unique_ptr<dds::Participant> participant;
  std::unique_ptr<match_sim::WorldImagePublisher> images;
  if (o.image_rate_hz > 0.0) {
    o.images.image_rate_hz = o.image_rate_hz;
    o.images.seed = o.seed;
    participant = std::make_unique<dds::Participant>(o.dds.resolve(), "naoloop sim-world");
    std::vector<std::string> ids;
    for (int k = 1; k <= o.robots; ++k) ids.push_back(match_sim::robot_id(k));
    images = std::make_unique<match_sim::WorldImagePublisher>(*participant, world, ids, o.images);
    o.server.after_cycle = [&images](const match_world::MatchWorld& w) { images->on_cycle(w); };
  }
  o.server.progress_every_cycles =
      static_cast<std::uint64_t>(std::lround(o.progress_every_s / world.config().physics.cycle_s));
  const match_world::WorldServerResult result =
      match_world::serve_match_world(o.server, world, stop, std::cout);
  report(result);
  if (images) std::cout << "sim-world: " << images->images_published() << " camera images published\n";
  if (!o.images_out.empty()) write_images(world, o.images_out);
  return stop.requested() && o.server.cycles != 0 && result.cycles < o.server.cycles ? kInterrupted : kOk;
}

}  // namespace

void add_sim_world_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<SimWorldOptions>();
  auto* cmd = app.add_subcommand(
      "sim-world",
      "one MuJoCo world of N NAOs and the ball, each robot behind its own LoLA socket, in lockstep");
  cmd->add_option("--lola-dir", o->server.lola_dir,
                  "directory of the robots' sockets (robot<k>.sock; created)")
      ->required();
  cmd->add_option("--robots", o->robots, "our robots, at their kick-off poses")->check(CLI::Range(1, 5));
  cmd->add_option("--opponents", o->opponents,
                  "none; static: standing obstacles at our poses mirrored; walking: the same, walking "
                  "towards the ball (0.15 m/s, stopping 0.25 m short of it)")
      ->check(CLI::IsMember({"none", "static", "walking"}));
  cmd->add_option("--seed", o->seed, "the world's seed (robot k's sensor noise: seed + k - 1)");
  cmd->add_option("--cycles", o->server.cycles, "world cycles of 12 ms to run (0: until SIGINT/SIGTERM)");
  cmd->add_flag("--real-time", o->server.real_time,
                "no faster than real time (else as fast as the robots answer)");
  cmd->add_option("--answer-timeout-cycles", o->server.answer_timeout_cycles,
                  "a connected robot's answer is awaited this many 12 ms cycles of wall time, then missed")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--wait-for-robots-s", o->server.wait_for_robots_s,
                  "before the first cycle, wait up to this long for every robot to connect")
      ->check(CLI::Range(0.0, 3600.0));
  cmd->add_option("--progress-every-s", o->progress_every_s,
                  "a progress line every so many simulated seconds")
      ->check(CLI::Range(0.012, 3600.0));
  cmd->add_option("--stats-out", o->server.stats_out,
                  "write the run's figures and counts as JSON at the end");
  cmd->add_option("--images-out", o->images_out,
                  "at the end, write what each robot's two cameras see as PNGs here (created)");
  cmd->add_option("--image-rate-hz", o->image_rate_hz,
                  "publish each robot's two camera images on naoloop/camera_image this often (simulated "
                  "time; 0: none)")
      ->check(CLI::Range(0.0, 60.0));
  cmd->add_option("--image-width", o->images.width_px, "published images' width in pixels")
      ->check(CLI::Range(32, 1280));
  cmd->add_option("--image-height", o->images.height_px, "published images' height in pixels")
      ->check(CLI::Range(24, 960));
  o->dds.add_to(*cmd);
  cmd->callback([o, &exit_code] { exit_code = run_sim_world(*o); });
}

}  // namespace naoloop::cli
