#include "motion_commands.h"

namespace naoloop::cli {

void add_motion_commands(CLI::App& app, int& exit_code) {
  add_bench_loop_command(app, exit_code);
  add_raw_echo_command(app, exit_code);
  add_bench_stability_command(app, exit_code);
  add_bench_walk_command(app, exit_code);
  add_demo_walk_command(app, exit_code);
  add_physics_model_command(app, exit_code);
  add_push_command(app, exit_code);
  add_sim_match_command(app, exit_code);
  add_sim_world_command(app, exit_code);
  add_tune_balance_command(app, exit_code);
}

}  // namespace naoloop::cli
