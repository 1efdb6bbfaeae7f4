// One robot cycle's readings on DDS, as every backend publishes them.
//
// WRITES  naoloop/joint_state     (sensor_stream) calibrated angles (raw + the joint offsets applied)
//                                 and raw angles, targets, stiffness, currents, temperatures, `moving`,
//                                 and which offsets are applied: version, station, stamp (0 / empty /
//                                 0 without offsets)
//         naoloop/inertial_state  (sensor_stream) torso roll and pitch with and without the inertial
//                                 offsets, gyro, accelerometer
//         naoloop/foot_pressure   (sensor_stream; only when built with_foot_pressure) the 8 FSRs in
//                                 LoLA order, per-foot totals
//         All of one cycle carry its sequence number and one stamp.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "calibration/offsets/robot_offsets.h"
#include "platform/dds/messages.h"
#include "platform/dds/participant.h"
#include "platform/robot/nao_joints.h"

namespace naoloop::sensing {

// What the robot measured in one cycle, no offsets applied.
struct RobotSample {
  std::array<double, robot::kNumJoints> position_rad{};   // encoders
  std::array<double, robot::kNumJoints> commanded_rad{};  // the targets sent
  std::array<double, robot::kNumJoints> stiffness{};      // applied, 0..1
  std::array<double, robot::kNumJoints> current_a{};
  std::array<double, robot::kNumJoints> temperature_c{};
  bool moving = false;
  double torso_roll_rad = 0.0;   // about x, as the inertial board computes it
  double torso_pitch_rad = 0.0;  // about y
  std::array<double, 3> gyro_rad_s{};
  std::array<double, 3> accel_m_s2{};
  std::array<double, 8> fsr_kg{};  // left front-left, front-right, rear-left, rear-right; then right
};

class SamplePublisher {
 public:
  SamplePublisher(dds::Participant& participant, std::string robot_id, bool with_foot_pressure);

  // Publishes the cycle's samples, with `applied` (if any) added to the raw readings.
  void publish(std::uint64_t stamp_ns, std::uint64_t sequence_number, const RobotSample& sample,
               const std::optional<offsets::RobotOffsets>& applied);

 private:
  const std::string robot_id_;
  dds::JointStateWriter joint_writer_;
  dds::InertialStateWriter inertial_writer_;
  std::optional<dds::FootPressureWriter> feet_writer_;
};

}  // namespace naoloop::sensing
