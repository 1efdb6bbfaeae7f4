// The two LoLA frames as plain values, in the project's units and frames (no MessagePack here).
//
// Sensor frame (the robot -> us, every 12 ms), keys in the robot's order:
//   RobotConfig 4 strings [body id, body version, head id, head version]
//   Accelerometer 3, Angles 2, Battery 4, Current 25, FSR 8, Gyroscope 3, Position 25, Sonar 2,
//   Stiffness 25, Temperature 25, Touch 14, Status 25   (numbers; joint arrays in LoLA's order)
// Actuator frame (us -> the robot, one per sensor frame), keys in alphabetical order as the public
// clients send them: Chest 3, LEar 10, LEye 24, LFoot 3, Position 25, REar 10, REye 24, RFoot 3,
// Skull 12, Sonar 2 (booleans), Stiffness 25.
//
// Units and frames here: joint arrays in WIRE order (robot/nao_joints.h; joint_order.h maps them),
// angles rad, rates rad/s, currents A, temperatures deg C, FSR kg, sonar m, LED intensities 0..1.
// Torso frame x forward, y left, z up. The accelerometer is the specific force in that frame, so an
// upright robot at rest reads +9.81 m/s^2 on z (the convention of common/calibration/rig and
// common/motion/physics); LoLA reports the opposite sign, and the codec negates all three axes
// (sensor_codec.cpp).
#pragma once

#include <array>
#include <string>

#include "robot_io/lola/joint_order.h"

namespace naoloop::lola {

using JointValues = std::array<double, kNumJoints>;

struct RobotConfig {
  std::string body_id;
  std::string body_version;
  std::string head_id;
  std::string head_version;
};

// LoLA's Battery array, in the order of sensor_codec.cpp's note.
struct Battery {
  double charge_fraction = 1.0;  // 0..1
  double status = 0.0;           // bit field of the battery board, as sent
  double current_a = 0.0;        // negative while discharging
  double temperature_c = 0.0;
};

struct SensorFrame {
  RobotConfig robot_config;
  std::array<double, 3> accel_m_s2{};  // specific force, torso frame (+z up at rest)
  std::array<double, 2> angles_rad{};  // torso roll (about x), pitch (about y) from the inertial board
  Battery battery;
  JointValues current_a{};
  std::array<double, 8> fsr_kg{};  // left front-left, front-right, rear-left, rear-right; then right
  std::array<double, 3> gyro_rad_s{};
  JointValues position_rad{};
  std::array<double, 2> sonar_m{};  // left, right
  JointValues stiffness{};          // 0..1
  JointValues temperature_c{};
  // chest button; head front, middle, rear; left foot bumper left, right; left hand back, left,
  // right; right foot bumper left, right; right hand back, left, right (0 or 1)
  std::array<double, 14> touch{};
  JointValues status{};  // per joint: the motor board's status, as sent
};

struct ActuatorFrame {
  JointValues position_rad{};
  JointValues stiffness{};
  std::array<double, 3> chest{};   // r, g, b
  std::array<double, 10> l_ear{};  // 10 blue LEDs
  std::array<double, 10> r_ear{};
  std::array<double, 24> l_eye{};  // 8 red, 8 green, 8 blue
  std::array<double, 24> r_eye{};
  std::array<double, 3> l_foot{};  // r, g, b
  std::array<double, 3> r_foot{};
  std::array<double, 12> skull{};
  std::array<bool, 2> sonar{{true, true}};  // left, right sonar on
};

}  // namespace naoloop::lola
