// naoloop fake-lola: serves LoLA's socket at 12 ms with the robot's exact frames, for tests and for
// users without a NAO (services/robot/sensing/fake_lola.h).
#include <memory>

#include "command.h"
#include "platform/dds/cli_options.h"
#include "platform/util/cli_validators.h"
#include "platform/util/stop_on_signal.h"
#include "robot/sensing/fake_lola.h"
#include "robot_commands.h"

namespace naoloop::cli {
namespace {

struct FakeLolaOptions {
  sensing::FakeLolaConfig config;
  dds::DdsFlags dds;
  bool physics = false;
  bool sim = false;
};

int run_fake_lola_command(FakeLolaOptions& o) {
  const int kinds = (o.physics ? 1 : 0) + (o.sim ? 1 : 0) + (o.config.replay_file.empty() ? 0 : 1);
  if (kinds > 1) throw util::InputError("--physics/--sim/--replay", "", "choose one robot behind the socket");
  o.config.robot_kind = o.physics                       ? "physics"
                        : o.sim                         ? "sim"
                        : !o.config.replay_file.empty() ? "replay"
                                                        : "standing";
  util::StopSignal stop;
  const util::StopOnSignal stop_on_signal(stop);  // SIGINT/SIGTERM end the serving
  sensing::run_fake_lola(o.config, o.dds.resolve(), stop);
  return kOk;
}

}  // namespace

void add_fake_lola_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<FakeLolaOptions>();
  auto* cmd = app.add_subcommand(
      "fake-lola", "serve LoLA's socket as a NAO V6 does: 12 ms frames, answers recorded (no robot needed)");
  cmd->add_option("--socket", o->config.socket_path, "the Unix socket to serve (a NAO's is /tmp/robocup)")
      ->required();
  cmd->add_flag("--physics", o->physics, "the MuJoCo NAO on a floor behind the socket (the motion loop)");
  cmd->add_flag("--sim", o->sim,
                "the calibration template's robot with hidden offsets behind the socket; it also publishes "
                "the camera images (needs --robot)");
  cmd->add_option("--replay", o->config.replay_file,
                  "send the sensor frames of this file (MessagePack maps) in turn")
      ->check(CLI::ExistingFile);
  cmd->add_option("--record-out", o->config.record_out,
                  "write every answer received (MessagePack maps) to this file");
  cmd->add_option("--stats-out", o->config.stats_out, "write the cycle counts as JSON at exit");
  cmd->add_option("--body-id", o->config.body_id,
                  "RobotConfig's body id (what the sensing service takes as robot id)")
      ->check(util::safe_name_validator());
  cmd->add_option("--duration-s", o->config.duration_s,
                  "stop after this many seconds of cycles (0: until SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--robot", o->config.robot_id, "sim: the robot id of the camera images")
      ->check(util::safe_name_validator());
  cmd->add_option("--seed", o->config.seed, "sim / physics: the seed of the simulated robot");
  cmd->add_option("--hidden", o->config.hidden_file, "sim: YAML of the hidden parameters (offsets_deg)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--truth-out", o->config.truth_out, "sim: write the hidden parameters (test rig only)");
  cmd->add_option("--backlash-deg", o->config.backlash_deg, "sim: joint backlash, hysteresis half-width")
      ->check(CLI::Range(0.0, 2.0));
  cmd->add_option("--image-rate-hz", o->config.image_rate_hz,
                  "sim: camera images per second per camera (0: none)")
      ->check(CLI::Range(0.0, 60.0));
  cmd->add_option("--image-width", o->config.image_width_px, "sim: image width in pixels")
      ->check(CLI::IsMember({320, 640, 1280}));
  cmd->add_option("--image-height", o->config.image_height_px, "sim: image height in pixels")
      ->check(CLI::IsMember({240, 480, 960}));
  o->dds.add_to(*cmd);
  cmd->callback([o, &exit_code] { exit_code = run_fake_lola_command(*o); });
}

}  // namespace naoloop::cli
