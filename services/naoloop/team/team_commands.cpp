#include "team_commands.h"

namespace naoloop::cli {

void add_team_commands(CLI::App& app, int& exit_code) {
  add_bench_team_command(app, exit_code);
  add_game_controller_command(app, exit_code);
  add_sim_team_command(app, exit_code);
}

}  // namespace naoloop::cli
