// One sensor cycle of a robot as the sensing service publishes it (joints, IMU at rest, feet), for
// the motion tests that drive the stability service without a robot.
#pragma once

#include <cstdint>
#include <string>

#include "platform/dds/messages.h"

namespace naoloop::motion_test {

inline void write_sensor_frame(dds::JointStateWriter& joints, dds::InertialStateWriter& inertial,
                               dds::FootPressureWriter& feet, const std::string& robot, std::uint64_t seq) {
  msg::JointState j;
  j.robot_id(robot);
  j.sequence_number(seq);
  joints.write(j);
  msg::InertialState in;
  in.robot_id(robot);
  in.sequence_number(seq);
  in.accel_m_s2({0.0, 0.0, 9.81});
  inertial.write(in);
  msg::FootPressure f;
  f.robot_id(robot);
  f.sequence_number(seq);
  feet.write(f);
}

}  // namespace naoloop::motion_test
