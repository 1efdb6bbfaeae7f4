#include "localization_commands.h"

namespace naoloop::cli {

void add_localization_commands(CLI::App& app, int& exit_code) {
  add_bench_localization_command(app, exit_code);
  add_bench_features_command(app, exit_code);
}

}  // namespace naoloop::cli
