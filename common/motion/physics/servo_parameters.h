// The NAO's joint servos (motor, gearbox and the motor board's position controller), from
// config/robots/nao_servo.yaml.
//
// File layout (unknown keys rejected):
//   groups:                 # one entry per kind of actuator
//     <group>:
//       kp_nm_per_rad: 40                 # position gain at stiffness 1
//       damping_nm_s_per_rad: 0.25        # servo damping (motor back-EMF through the driver), x stiffness
//       passive_damping_nm_s_per_rad: 0.05  # gearbox viscous damping, always present
//       friction_nm: 0.03                 # gearbox dry friction, always present
//       armature_kg_m2: 0.0019            # rotor inertia seen at the joint (J_rotor * ratio^2)
//       torque_limit_nm: 7.78             # stall torque at the joint, at stiffness 1
//       speed_limit_rad_s: 6.40           # no-load speed at the joint
//       torque_per_ampere_nm_per_a: 0.8   # joint torque per motor ampere (for the current reading)
//   joints:                 # every one of the 25 wire joints -> its group
//     HeadYaw: head
//   temperature:            # first-order motor heating: dT/dt = (ambient + rise * I^2 - T) / tau
//     ambient_c: 30
//     rise_k_per_a2: 80
//     time_constant_s: 600
#pragma once

#include <array>
#include <string>

#include "platform/robot/nao_joints.h"

namespace naoloop::physics {

struct JointServo {
  std::string group;
  double kp_nm_per_rad = 0.0;
  double damping_nm_s_per_rad = 0.0;
  double passive_damping_nm_s_per_rad = 0.0;
  double friction_nm = 0.0;
  double armature_kg_m2 = 0.0;
  double torque_limit_nm = 0.0;
  double speed_limit_rad_s = 0.0;
  double torque_per_ampere_nm_per_a = 1.0;
};

struct MotorTemperature {
  double ambient_c = 30.0;
  double rise_k_per_a2 = 0.0;
  double time_constant_s = 600.0;
};

struct ServoParameters {
  std::string source;
  std::array<JointServo, robot::kNumJoints> joints;  // wire order
  MotorTemperature temperature;

  const JointServo& of(robot::Joint joint) const { return joints[robot::index(joint)]; }
};

// Throws util::InputError naming the file and the field for any problem.
ServoParameters load_servo_parameters(const std::string& path);

}  // namespace naoloop::physics
