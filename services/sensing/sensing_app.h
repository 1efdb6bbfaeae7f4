// The sensing service: publishes one robot's joint and inertial state every motion cycle.
//
// WRITES  naoloop/joint_state     (JointState, keyed by robot id, sensor_stream QoS)
//         naoloop/inertial_state  (InertialState, keyed by robot id, sensor_stream QoS)
// READS   naoloop/calibration_offsets (durable; only this robot's key is taken). A newer version
//         is stored atomically in <config_dir>/offsets.yaml, then applied to the joint and
//         inertial readings (calibrated = raw + offset); on start the stored file is loaded.
// PARAMETERS
//   robot_id     which robot this is (the key of every sample)
//   rate_hz      motion cycle rate, 100 Hz as on the NAO's motion thread
//   backend      "sim": the simulated NAO on the template (common/sim)
//   config_dir   where the robot keeps its offsets ($HOME/.naoloop/robot/<robot_id> by default)
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "dds/messages.h"
#include "offsets/robot_offsets.h"
#include "sim/simulated_robot.h"

namespace naoloop::sensing {

struct SensingConfig {
  std::string robot_id;
  double rate_hz = 100.0;
  std::uint64_t seed = 1;
  double duration_s = 0.0;  // 0: run until stopped
  std::string config_dir;   // empty: $HOME/.naoloop/robot/<robot_id>
};

// Where a robot keeps its offsets file.
std::string offsets_path(const SensingConfig& config);

class SensingApp {
 public:
  SensingApp(const dds::DdsOptions& dds_options, const SensingConfig& config);

  // Publishes until stop() or a shutdown signal (or duration_s). Returns the cycles published.
  std::uint64_t run();

 private:
  void publish_cycle(std::uint64_t sequence_number);
  void on_offsets(const msg::CalibrationOffsets& message);

  std::mutex offsets_mutex_;
  std::optional<offsets::RobotOffsets> offsets_;  // applied to every reading

  SensingConfig config_;
  sim::SimulatedRobot robot_;
  dds::Participant participant_;
  dds::JointStateWriter joint_writer_;
  dds::InertialStateWriter inertial_writer_;
  dds::CalibrationOffsetsReader offsets_reader_;  // last: its callback uses the members above
};

}  // namespace naoloop::sensing
