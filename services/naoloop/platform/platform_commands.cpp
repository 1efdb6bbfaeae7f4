#include "platform_commands.h"

namespace naoloop::cli {

void add_platform_commands(CLI::App& app, int& exit_code) {
  add_bag_command(app, exit_code);
  add_bench_dds_command(app, exit_code);
  add_bench_dds_rows_command(app, exit_code);
  add_echo_command(app, exit_code);
  add_fk_command(app, exit_code);
  add_record_command(app, exit_code);
  add_replay_command(app, exit_code);
  add_security_command(app, exit_code);
  add_topics_command(app, exit_code);
  add_view_command(app, exit_code);
}

}  // namespace naoloop::cli
