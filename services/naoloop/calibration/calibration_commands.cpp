#include "calibration_commands.h"

namespace naoloop::cli {

void add_calibration_commands(CLI::App& app, int& exit_code) {
  add_bench_accuracy_command(app, exit_code);
  add_calibrate_command(app, exit_code);
  add_demo_command(app, exit_code);
  add_detect_command(app, exit_code);
  add_render_command(app, exit_code);
  add_observe_command(app, exit_code);
  add_offsets_command(app, exit_code);
  add_plan_poses_command(app, exit_code);
  add_sim_render_command(app, exit_code);
  add_solve_command(app, exit_code);
}

}  // namespace naoloop::cli
