// The sensing service: publishes one robot's joint and inertial state every motion cycle.
//
// WRITES  naoloop/joint_state     (JointState, keyed by robot id, sensor_stream QoS)
//         naoloop/inertial_state  (InertialState, keyed by robot id, sensor_stream QoS)
// PARAMETERS
//   robot_id     which robot this is (the key of every sample)
//   rate_hz      motion cycle rate, 100 Hz as on the NAO's motion thread
//   backend      "sim": the simulated NAO on the template (common/sim)
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "dds/messages.h"
#include "sim/simulated_robot.h"

namespace naoloop::sensing {

struct SensingConfig {
  std::string robot_id;
  double rate_hz = 100.0;
  std::uint64_t seed = 1;
  double duration_s = 0.0;  // 0: run until stopped
};

class SensingApp {
 public:
  SensingApp(const dds::DdsOptions& dds_options, const SensingConfig& config);

  // Publishes until stop() or a shutdown signal (or duration_s). Returns the cycles published.
  std::uint64_t run();

 private:
  void publish_cycle(std::uint64_t sequence_number);

  SensingConfig config_;
  sim::SimulatedRobot robot_;
  dds::Participant participant_;
  dds::JointStateWriter joint_writer_;
  dds::InertialStateWriter inertial_writer_;
};

}  // namespace naoloop::sensing
