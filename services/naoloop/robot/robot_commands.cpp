#include "robot_commands.h"

namespace naoloop::cli {

void add_robot_commands(CLI::App& app, int& exit_code) { add_fake_lola_command(app, exit_code); }

}  // namespace naoloop::cli
