// naoloop-sensing as one application: one robot's readings on DDS, from the robot backend the
// configuration names (robot_backend.h: sim, physics, lola).
//
// WRITES  naoloop/joint_state, naoloop/inertial_state (every backend, every cycle);
//         naoloop/foot_pressure (physics, lola); naoloop/camera_image (sim, or --cameras v4l2);
//         naoloop/calibration_status (sim, lola)
// READS   naoloop/calibration_command, naoloop/calibration_offsets (sim, lola);
//         naoloop/joint_command (physics, lola); naoloop/push_command (every backend);
//         naoloop/joint_state of other writers of this robot's key (robot_id_guard.h)
// Each backend's header lists its topics and parameters in full.
// PARAMETERS  sensing_config.h (one struct: the shared fields, then a section per backend)
//
// The application owns its stop signal: stop() ends the backend's start-up waits (the robot-id
// check, LoLA's socket) and its loop; two SensingApps in one process stop one by one.
#pragma once

#include <memory>

#include "platform/dds/dds_options.h"
#include "platform/util/application.h"
#include "platform/util/stop_signal.h"
#include "robot/sensing/robot_backend.h"
#include "robot/sensing/sensing_config.h"

namespace naoloop::sensing {

class SensingApp final : public util::Application {
 public:
  // Checks the configuration (check_robot_backend: util::InputError, exit 2); opens nothing.
  SensingApp(const dds::DdsOptions& dds_options, const SensingConfig& config);

  // Builds the backend, then runs it until stop() or its own end. The backend is built here, not
  // in the constructor, so that stop() also ends its start-up waits.
  void run() override;
  void stop() override { stop_.request(); }

 private:
  dds::DdsOptions dds_options_;
  SensingConfig config_;
  util::StopSignal stop_;
};

}  // namespace naoloop::sensing
