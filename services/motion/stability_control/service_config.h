// The stability service's settings from its config file (`naoloop-stability --config FILE`), and the
// one check of a balance controller's name, whichever source named it.
//
// FILE (YAML, every key optional; a flag given on the command line wins over the file):
//   engine: walk2014           # walk2014 or preview (walk_engines::walking_engine_names())
//   controller: torso_p        # any name stability::balance_controller_names() lists
//   rate_hz: 83.333            # the robot's cycle rate
//   walk_config: walk.yaml     # relative paths are relative to the config file
//   preview_config: preview_walk.yaml
//   balance_config: balance.yaml
//   duration_s: 0
#pragma once

#include <string>

#include "motion/stability_control/stability_app.h"

namespace naoloop::stability_control {

// Which fields of a StabilityConfig the command line set (those the file must not overwrite).
struct GivenOnCommandLine {
  bool engine = false;
  bool controller = false;
  bool rate_hz = false;
  bool walk_config = false;
  bool preview_config = false;
  bool balance_config = false;
  bool duration_s = false;
};

// Fills the fields of `config` the command line did not give from the file at `path`. Throws
// util::InputError naming the file and the field (an unknown key, a value out of range, a missing
// parameter file, an unknown controller).
void apply_config_file(const std::string& path, const GivenOnCommandLine& given, StabilityConfig& config);

// Throws util::InputError(`source`, ...) unless `name` is one of balance_controller_names(); the
// message lists the known names. `source` is the flag or the file's field that named it.
void check_controller_name(const std::string& name, const std::string& source);

// "none, torso_p, ..." (for help texts and messages).
std::string known_controller_names();

}  // namespace naoloop::stability_control
