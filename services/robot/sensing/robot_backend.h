// One robot behind the sensing service: the interface every backend implements, and the one place
// that picks a backend by name.
//   sim      sim_backend.h      the calibration template's robot (common/calibration/rig)
//   physics  physics_backend.h  a MuJoCo NAO on a floor (common/motion/physics), if built
//   lola     lola_backend.h     a NAO V6 behind LoLA's socket (common/robot_io/lola), if built
// A backend's constructor joins DDS (after the robot-id check, robot_id_guard.h) and throws on
// failure; run() publishes until the stop signal it was built with is requested, or its own end.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "platform/dds/dds_options.h"
#include "platform/util/stop_signal.h"
#include "robot/sensing/sensing_config.h"

namespace naoloop::sensing {

class RobotBackend {
 public:
  virtual ~RobotBackend() = default;
  // Publishes the robot's readings every cycle (and follows its commands) until stopped or
  // duration_s; says on stderr what it did. Returns the cycles run. Throws on failure.
  virtual std::uint64_t run() = 0;
};

// The backends of this build, in the order --backend lists them.
std::vector<std::string> robot_backend_names();

// Throws util::InputError for a configuration the named backend cannot run (unknown backend,
// a physics rate that is not whole 2 ms steps), before anything is opened.
void check_robot_backend(const SensingConfig& config);

// Builds config.backend; `stop` outlives the backend and ends its start-up waits and its run().
std::unique_ptr<RobotBackend> make_robot_backend(const dds::DdsOptions& dds_options,
                                                 const SensingConfig& config, const util::StopSignal& stop);

}  // namespace naoloop::sensing
