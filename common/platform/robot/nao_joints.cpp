#include "platform/robot/nao_joints.h"

namespace naoloop::robot {

std::optional<std::size_t> joint_index(std::string_view joint_name) {
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    if (kJointNames[i] == joint_name) return i;
  }
  return std::nullopt;
}

JointLimits joint_limits(Joint j) {
  // Radians, NAO H25 V5/V6 published limits; the right leg and arm mirror the left.
  static constexpr std::array<JointLimits, kNumJoints> kLimits = {{
      {-2.08567, 2.08567},     // HeadYaw
      {-0.671952, 0.514872},   // HeadPitch
      {-2.08567, 2.08567},     // LShoulderPitch
      {-0.314159, 1.32645},    // LShoulderRoll
      {-2.08567, 2.08567},     // LElbowYaw
      {-1.54462, -0.0349066},  // LElbowRoll
      {-1.82387, 1.82387},     // LWristYaw
      {-1.14529, 0.740718},    // LHipYawPitch
      {-0.379435, 0.79046},    // LHipRoll
      {-1.53589, 0.48398},     // LHipPitch
      {-0.0923279, 2.11255},   // LKneePitch
      {-1.18944, 0.922581},    // LAnklePitch
      {-0.397761, 0.768992},   // LAnkleRoll
      {-0.79046, 0.379435},    // RHipRoll
      {-1.53589, 0.48398},     // RHipPitch
      {-0.0923279, 2.11255},   // RKneePitch
      {-1.1863, 0.932006},     // RAnklePitch
      {-0.768992, 0.397761},   // RAnkleRoll
      {-2.08567, 2.08567},     // RShoulderPitch
      {-1.32645, 0.314159},    // RShoulderRoll
      {-2.08567, 2.08567},     // RElbowYaw
      {0.0349066, 1.54462},    // RElbowRoll
      {-1.82387, 1.82387},     // RWristYaw
      {0.0, 1.0},              // LHand (fraction open)
      {0.0, 1.0},              // RHand
  }};
  return kLimits[index(j)];
}

std::array<double, kNumJoints> standing_pose_rad() {
  std::array<double, kNumJoints> q{};
  q[index(Joint::kLShoulderPitch)] = 1.57;
  q[index(Joint::kRShoulderPitch)] = 1.57;
  q[index(Joint::kLShoulderRoll)] = 0.1;
  q[index(Joint::kRShoulderRoll)] = -0.1;
  q[index(Joint::kLElbowRoll)] = -0.05;
  q[index(Joint::kRElbowRoll)] = 0.05;
  // Knees slightly bent, torso upright: hip + knee + ankle pitch sum to zero.
  for (Joint hip : {Joint::kLHipPitch, Joint::kRHipPitch}) q[index(hip)] = -0.35;
  for (Joint knee : {Joint::kLKneePitch, Joint::kRKneePitch}) q[index(knee)] = 0.70;
  for (Joint ankle : {Joint::kLAnklePitch, Joint::kRAnklePitch}) q[index(ankle)] = -0.35;
  return q;
}

}  // namespace naoloop::robot
