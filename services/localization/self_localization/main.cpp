// naoloop-localization: one robot's self-localization (see localization_app.h).
#include <CLI/CLI.hpp>
#include <memory>

#include "platform/dds/cli_options.h"
#include "platform/util/application.h"
#include "platform/util/cli_validators.h"
#include "self_localization/localization_app.h"

using naoloop::self_localization::LocalizationApp;
using naoloop::self_localization::LocalizationConfig;

int main(int argc, char** argv) {
  CLI::App app{
      "naoloop-localization: one robot's self-localization (AMCL) from its field features, odometry and "
      "the GameController; publishes naoloop/robot_pose"};
  LocalizationConfig config;
  naoloop::dds::DdsFlags dds_flags;
  app.add_option("--robot", config.robot_id, "robot id, the key of every sample (e.g. nao-3)")
      ->required()
      ->check(naoloop::util::safe_name_validator());
  app.add_option("--player", config.player, "player number 1..5: its initial poses and its penalty")
      ->required()
      ->check(CLI::Range(1, 5));
  app.add_option("--field", config.field_file, "field file (default: config/field/spl_field.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--seed", config.seed, "the particle filter's seed");
  app.add_option("--odometry-wait-s", config.odometry_wait_s,
                 "how long a frame waits for the odometry of its time")
      ->check(CLI::Range(0.0, 10.0));
  app.add_option("--team-ball", config.use_team_ball,
                 "weigh each frame's ball against the teammates' ball (naoloop/team_ball): true or false")
      ->default_val(true);
  app.add_option("--duration-s", config.duration_s, "stop after this many seconds (0: until SIGINT/SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  dds_flags.add_to(app);
  return naoloop::util::run_service("naoloop-localization", app, argc, argv, [&] {
    return std::make_unique<LocalizationApp>(dds_flags.resolve(), config);
  });
}
