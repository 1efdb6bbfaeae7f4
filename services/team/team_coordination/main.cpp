// naoloop-team: one robot's team coordination (see team_app.h).
#include <CLI/CLI.hpp>
#include <memory>

#include "platform/dds/cli_options.h"
#include "platform/util/application.h"
#include "platform/util/cli_validators.h"
#include "platform/util/input_error.h"
#include "team/core/roles.h"
#include "team/team_coordination/team_app.h"

using naoloop::team_coordination::TeamApp;
using naoloop::team_coordination::TeamConfig;

int main(int argc, char** argv) {
  CLI::App app{
      "naoloop-team: one robot's team coordination: GameController, SPL team messages, task assignment"};
  TeamConfig config;
  naoloop::dds::DdsFlags dds_flags;
  std::string method = "posts_roles";
  app.add_option("--robot", config.robot_id, "robot id, the key of every sample (e.g. nao-3)")
      ->required()
      ->check(naoloop::util::safe_name_validator());
  app.add_option("--player", config.player, "player number 1..5 (1: goalkeeper)")
      ->required()
      ->check(CLI::Range(1, 5));
  app.add_option("--team", config.team, "team number 1..254 (team port 10000 + team)")
      ->check(CLI::Range(1, 254));
  app.add_option("--method", method, "assignment method (claims: the loss-tolerant protocol)")
      ->check(CLI::IsMember({"claims", "posts_roles", "auction"}));
  app.add_option("--formation", config.formation_file, "formation YAML (default: config/team/formation.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--bind", config.bind_address, "address the UDP ports are bound to (0.0.0.0: all)");
  app.add_option("--gc-port", config.gc_port, "GameController data port (0: any free port)")
      ->check(CLI::Range(0, 65535));
  app.add_option("--return-port", config.return_port, "GameController return data port")
      ->check(CLI::Range(1, 65535));
  app.add_option("--team-port", config.team_port,
                 "team message port to listen on (default 10000 + team; 0: any free port)")
      ->check(CLI::Range(0, 65535));
  app.add_option("--team-dest", config.team_dest,
                 "where team messages go, ADDR:PORT (default: broadcast 255.255.255.255:10000+team)");
  app.add_option("--team-size", config.team_size, "robots sharing the message budget")
      ->check(CLI::Range(1, 5));
  app.add_option("--budget-reserve", config.budget_reserve, "team messages kept back for the end of the game")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--heartbeat-s", config.send.heartbeat_s,
                 "posts_roles, auction: send at least this often (budget permitting)")
      ->check(CLI::PositiveNumber);
  app.add_option("--min-interval-s", config.send.min_interval_s,
                 "posts_roles, auction: never send more often than this")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--pose-timeout-cycles", config.pose_timeout_cycles,
                 "use naoloop/robot_pose while an estimate arrived within this many team cycles")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--duration-s", config.duration_s, "stop after this many seconds (0: until SIGINT/SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  dds_flags.add_to(app);
  return naoloop::util::run_service("naoloop-team", app, argc, argv, [&] {
    if (!naoloop::team::method_from_name(method, &config.method))
      throw naoloop::util::InputError("--method", "", "unknown method " + method);
    return std::make_unique<TeamApp>(dds_flags.resolve(), config);
  });
}
