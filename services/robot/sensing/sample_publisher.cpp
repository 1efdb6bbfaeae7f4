#include "robot/sensing/sample_publisher.h"

namespace naoloop::sensing {
namespace {

std::array<float, robot::kNumJoints> to_float(const std::array<double, robot::kNumJoints>& values) {
  std::array<float, robot::kNumJoints> out{};
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) out[i] = static_cast<float>(values[i]);
  return out;
}

}  // namespace

SamplePublisher::SamplePublisher(dds::Participant& participant, std::string robot_id, bool with_foot_pressure)
    : robot_id_(std::move(robot_id)),
      joint_writer_(participant, dds::topics::kJointState),
      inertial_writer_(participant, dds::topics::kInertialState) {
  if (with_foot_pressure) feet_writer_.emplace(participant, dds::topics::kFootPressure);
}

void SamplePublisher::publish(std::uint64_t stamp_ns, std::uint64_t sequence_number,
                              const RobotSample& sample,
                              const std::optional<offsets::RobotOffsets>& applied) {
  std::array<double, robot::kNumJoints> calibrated = sample.position_rad;
  std::array<double, 2> inertial_offset{};
  msg::JointState joints;
  joints.offsets_version(0);
  if (applied) {
    for (std::size_t i = 0; i < calibrated.size(); ++i) calibrated[i] += applied->joint_offset_rad[i];
    inertial_offset = applied->inertial_offset_rad;
    joints.offsets_version(applied->version);  // the offsets applied here: the ones in the stored file
    joints.offsets_station_id(applied->station_id);
    joints.offsets_stamp_ns(applied->stamp_ns);
  }
  joints.robot_id(robot_id_);
  joints.stamp_ns(stamp_ns);
  joints.sequence_number(sequence_number);
  joints.position_rad(calibrated);
  joints.raw_position_rad(sample.position_rad);
  joints.commanded_rad(sample.commanded_rad);
  joints.current_a(to_float(sample.current_a));
  joints.temperature_c(to_float(sample.temperature_c));
  joints.moving(sample.moving);
  joints.stiffness(sample.stiffness);
  joint_writer_.write(joints);

  msg::InertialState inertial;
  inertial.robot_id(robot_id_);
  inertial.stamp_ns(stamp_ns);
  inertial.sequence_number(sequence_number);
  inertial.torso_roll_rad(sample.torso_roll_rad + inertial_offset[0]);
  inertial.torso_pitch_rad(sample.torso_pitch_rad + inertial_offset[1]);
  inertial.raw_torso_roll_rad(sample.torso_roll_rad);
  inertial.raw_torso_pitch_rad(sample.torso_pitch_rad);
  inertial.offsets_version(joints.offsets_version());
  inertial.gyro_rad_s(sample.gyro_rad_s);
  inertial.accel_m_s2(sample.accel_m_s2);
  inertial_writer_.write(inertial);

  if (!feet_writer_) return;
  const auto& fsr = sample.fsr_kg;
  msg::FootPressure feet;
  feet.robot_id(robot_id_);
  feet.stamp_ns(stamp_ns);
  feet.sequence_number(sequence_number);
  feet.fsr_kg(fsr);
  feet.left_total_kg(fsr[0] + fsr[1] + fsr[2] + fsr[3]);
  feet.right_total_kg(fsr[4] + fsr[5] + fsr[6] + fsr[7]);
  feet_writer_->write(feet);
}

}  // namespace naoloop::sensing
