// naoloop-stability: the walking engine and a balance controller for one robot (see stability_app.h).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "motion/stability_control/service_config.h"
#include "motion/stability_control/stability_app.h"
#include "motion/walk_engines/engine_factory.h"
#include "platform/dds/cli_options.h"
#include "platform/util/application.h"
#include "platform/util/cli_validators.h"
#include "platform/util/realtime_priority.h"

int main(int argc, char** argv) {
  CLI::App app{"naoloop-stability: walks one NAO: reads its sensor frames, publishes its joint commands"};
  naoloop::stability_control::StabilityConfig config;
  naoloop::dds::DdsFlags dds_flags;
  app.add_option("--robot", config.robot_id, "robot id (e.g. nao-7)")
      ->required()
      ->check(naoloop::util::safe_name_validator());
  std::string config_file;
  app.add_option(
         "--config", config_file,
         "service settings (YAML: engine, controller, rate_hz, walk_config, preview_config, balance_config, "
         "duration_s); "
         "flags win over the file")
      ->check(CLI::ExistingFile);
  auto* engine_option = app.add_option("--engine", config.engine,
                                       "walking engine: walk2014 (the Walk2014 port) or preview (ZMP preview "
                                       "control) (default " +
                                           config.engine + ")");
  auto* controller_option =
      app.add_option("--controller", config.controller,
                     "balance controller, one of: " + naoloop::stability_control::known_controller_names() +
                         " (default " + config.controller + ")");
  auto* rate_option =
      app.add_option("--rate-hz", config.rate_hz, "the robot's cycle rate (83.3 as LoLA, or 100)")
          ->check(CLI::Range(1.0, 1000.0));
  auto* walk_option = app.add_option("--walk-config", config.walk_config,
                                     "walking parameters (default: config/motion/walk.yaml)")
                          ->check(CLI::ExistingFile);
  auto* preview_option = app.add_option("--preview-config", config.preview_config,
                                        "preview walk parameters (default: config/motion/preview_walk.yaml)")
                             ->check(CLI::ExistingFile);
  auto* balance_option = app.add_option("--balance-config", config.balance_config,
                                        "balance controller parameters (default: config/motion/balance.yaml)")
                             ->check(CLI::ExistingFile);
  auto* duration_option = app.add_option("--duration-s", config.duration_s,
                                         "stop after this many seconds (0: until SIGINT/SIGTERM)")
                              ->check(CLI::NonNegativeNumber);
  int rt_priority = 0;
  app.add_option("--rt-priority", rt_priority,
                 "run under SCHED_FIFO at this priority (1..99; 0: normal scheduling)")
      ->check(CLI::Range(0, 99));
  dds_flags.add_to(app);
  return naoloop::util::run_service("naoloop-stability", app, argc, argv, [&] {
    if (!config_file.empty()) {
      naoloop::stability_control::GivenOnCommandLine given;
      given.engine = engine_option->count() > 0;
      given.controller = controller_option->count() > 0;
      given.rate_hz = rate_option->count() > 0;
      given.walk_config = walk_option->count() > 0;
      given.preview_config = preview_option->count() > 0;
      given.balance_config = balance_option->count() > 0;
      given.duration_s = duration_option->count() > 0;
      naoloop::stability_control::apply_config_file(config_file, given, config);
    }
    naoloop::stability_control::check_controller_name(config.controller, "--controller");
    naoloop::walk_engines::check_engine_name(config.engine);
    if (const std::string why = naoloop::util::set_realtime_priority(rt_priority); !why.empty()) {
      std::cerr << "naoloop-stability: " << why << "; normal scheduling\n";
    }
    return std::make_unique<naoloop::stability_control::StabilityApp>(dds_flags.resolve(), config);
  });
}
