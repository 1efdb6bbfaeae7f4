// naoloop-behaviour: one robot's behaviour (see behaviour_app.h).
#include <CLI/CLI.hpp>
#include <memory>

#include "behaviour_control/behaviour_app.h"
#include "platform/dds/cli_options.h"
#include "platform/util/application.h"
#include "platform/util/cli_validators.h"

using naoloop::behaviour_control::BehaviourApp;
using naoloop::behaviour_control::BehaviourConfig;

int main(int argc, char** argv) {
  CLI::App app{
      "naoloop-behaviour: one robot's behaviour from its pose (naoloop/robot_pose), its team's decision "
      "(naoloop/team_decision) and the game (naoloop/game_control); publishes naoloop/walk_request"};
  BehaviourConfig config;
  naoloop::dds::DdsFlags dds_flags;
  bool no_kick = false;
  app.add_option("--robot", config.robot_id, "robot id, the key of every sample (e.g. nao-3)")
      ->required()
      ->check(naoloop::util::safe_name_validator());
  app.add_option("--rate-hz", config.rate_hz, "walk requests per second")->check(CLI::Range(1.0, 100.0));
  app.add_option("--pose-timeout-s", config.pose_timeout_s, "an older pose is stale: stand")
      ->check(CLI::PositiveNumber);
  app.add_option("--decision-timeout-s", config.decision_timeout_s, "an older team decision is stale: stand")
      ->check(CLI::PositiveNumber);
  app.add_option("--game-timeout-s", config.game_timeout_s, "an older GameController relay is stale: stand")
      ->check(CLI::PositiveNumber);
  app.add_option("--formation", config.formation_file, "formation file (default: config/team/formation.yaml)")
      ->check(CLI::ExistingFile);
  app.add_flag("--no-kick", no_kick,
               "the Leader dribbles instead of kicking (the preview engine does not kick)");
  app.add_option("--duration-s", config.duration_s, "stop after this many seconds (0: until SIGINT/SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  dds_flags.add_to(app);
  return naoloop::util::run_service("naoloop-behaviour", app, argc, argv, [&] {
    config.kick = !no_kick;
    return std::make_unique<BehaviourApp>(dds_flags.resolve(), config);
  });
}
