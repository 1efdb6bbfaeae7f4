#include "robot/sensing/robot_backend.h"

#include "platform/util/input_error.h"
#include "robot/sensing/sim_backend.h"
#ifdef NAOLOOP_HAVE_PHYSICS
#include "robot/sensing/physics_backend.h"
#endif
#ifdef NAOLOOP_HAVE_LOLA
#include "robot/sensing/lola_backend.h"
#endif

namespace naoloop::sensing {

std::vector<std::string> robot_backend_names() {
  std::vector<std::string> names = {"sim"};
#ifdef NAOLOOP_HAVE_PHYSICS
  names.push_back("physics");
#endif
#ifdef NAOLOOP_HAVE_LOLA
  names.push_back("lola");
#endif
  return names;
}

void check_robot_backend(const SensingConfig& config) {
  if (config.backend == "sim" || config.backend == "lola") {
#ifndef NAOLOOP_HAVE_LOLA
    if (config.backend == "lola") throw util::InputError("--backend", "", "this build has no lola backend");
#endif
    return;
  }
  if (config.backend == "physics") {
#ifdef NAOLOOP_HAVE_PHYSICS
    physics_cycle_s(physics_rate_hz(config));  // a rate the physics can step: else exit 2
    return;
#else
    throw util::InputError("--backend", "", "this build has no physics backend");
#endif
  }
  throw util::InputError("--backend", "", "unknown robot backend '" + config.backend + "'");
}

std::unique_ptr<RobotBackend> make_robot_backend(const dds::DdsOptions& dds_options,
                                                 const SensingConfig& config, const util::StopSignal& stop) {
  check_robot_backend(config);
#ifdef NAOLOOP_HAVE_LOLA
  if (config.backend == "lola") return std::make_unique<LolaBackend>(dds_options, config, stop);
#endif
#ifdef NAOLOOP_HAVE_PHYSICS
  if (config.backend == "physics") return std::make_unique<PhysicsBackend>(dds_options, config, stop);
#endif
  return std::make_unique<SimBackend>(dds_options, config, stop);
}

}  // namespace naoloop::sensing
