// The `naoloop` command tree (command.h).
#include "command.h"

#include <algorithm>
#include <vector>

#include "calibration/calibration_commands.h"
#include "localization/localization_commands.h"
#include "motion/motion_commands.h"
#include "platform/platform_commands.h"
#include "platform/util/cli_numbers.h"
#include "robot/robot_commands.h"
#include "team/team_commands.h"

namespace naoloop::cli {
namespace {

// `naoloop --help` lists the commands in name order, whichever system adds them.
void sort_subcommands(CLI::App& app) {
  std::vector<CLI::App_p> commands;
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    commands.push_back(app.get_subcommand_ptr(sub));
  }
  std::stable_sort(commands.begin(), commands.end(),
                   [](const CLI::App_p& a, const CLI::App_p& b) { return a->get_name() < b->get_name(); });
  for (const auto& command : commands) app.remove_subcommand(command.get());
  for (auto& command : commands) app.add_subcommand(std::move(command));
}

}  // namespace

void add_all_commands(CLI::App& app, int& exit_code) {
  add_platform_commands(app, exit_code);
  add_robot_commands(app, exit_code);
  add_calibration_commands(app, exit_code);
  add_motion_commands(app, exit_code);
  add_team_commands(app, exit_code);
  add_localization_commands(app, exit_code);
  sort_subcommands(app);
  util::add_number_checks(app);  // NaN, infinity and out-of-range integers: exit 2, the flag named
}

}  // namespace naoloop::cli
