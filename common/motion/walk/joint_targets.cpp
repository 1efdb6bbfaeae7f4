#include "motion/walk/joint_targets.h"

#include <algorithm>

namespace naoloop::walk {
namespace {

using robot::index;
using robot::Joint;

constexpr std::array<Joint, 6> kLeftLeg = {Joint::kLHipYawPitch, Joint::kLHipRoll,    Joint::kLHipPitch,
                                           Joint::kLKneePitch,   Joint::kLAnklePitch, Joint::kLAnkleRoll};
constexpr std::array<Joint, 5> kRightLeg = {Joint::kRHipRoll, Joint::kRHipPitch, Joint::kRKneePitch,
                                            Joint::kRAnklePitch, Joint::kRAnkleRoll};

bool is_leg(std::size_t j) { return j >= index(Joint::kLHipYawPitch) && j <= index(Joint::kRAnkleRoll); }

}  // namespace

void set_stiffness(double leg, double arm, double head, WalkOutput& out) {
  for (std::size_t j = 0; j < robot::kNumJoints; ++j) {
    out.stiffness[j] = is_leg(j) ? leg : j <= index(Joint::kHeadPitch) ? head : arm;
  }
}

stability::BalanceInput balance_input(const WalkSensors& sensors, const WalkOutput& out) {
  stability::BalanceInput in;
  in.dt_s = sensors.dt_s;
  in.gyro_rad_s = sensors.gyro_rad_s;
  in.torso_roll_rad = sensors.torso_roll_rad;
  in.torso_pitch_rad = sensors.torso_pitch_rad;
  in.reference_roll_rad = out.reference_roll_rad;
  in.reference_pitch_rad = out.reference_pitch_rad;
  in.fsr_kg = sensors.fsr_kg;
  in.mode = out.mode;
  in.support = out.support;
  in.phase = out.phase;
  return in;
}

void add_balance_and_clamp(WalkOutput& out) {
  JointLimitTable limits;
  for (std::size_t j = 0; j < robot::kNumJoints; ++j) limits[j] = robot::joint_limits(static_cast<Joint>(j));
  add_balance_and_clamp(out, limits);
}

JointLimitTable joint_limits_of(const kinematics::RobotModel& robot) {
  JointLimitTable limits;
  for (std::size_t j = 0; j < robot::kNumJoints; ++j) {
    const std::string name(robot::name(static_cast<Joint>(j)));
    limits[j] = robot::joint_limits(static_cast<Joint>(j));
    if (robot.has_joint(name) && robot.joint(name).has_limits)
      limits[j] = {robot.joint(name).lower, robot.joint(name).upper};
  }
  return limits;
}

void add_balance_and_clamp(WalkOutput& out, const JointLimitTable& limits) {
  const stability::BalanceAdjustment& b = out.balance;
  out.position_rad[index(Joint::kLAnklePitch)] += b.left_ankle_pitch_rad;
  out.position_rad[index(Joint::kRAnklePitch)] += b.right_ankle_pitch_rad;
  out.position_rad[index(Joint::kLAnkleRoll)] += b.left_ankle_roll_rad;
  out.position_rad[index(Joint::kRAnkleRoll)] += b.right_ankle_roll_rad;
  out.position_rad[index(Joint::kLHipPitch)] += b.left_hip_pitch_rad;
  out.position_rad[index(Joint::kRHipPitch)] += b.right_hip_pitch_rad;
  out.position_rad[index(Joint::kLHipRoll)] += b.left_hip_roll_rad;
  out.position_rad[index(Joint::kRHipRoll)] += b.right_hip_roll_rad;
  for (std::size_t j = 0; j < robot::kNumJoints; ++j) {
    const robot::JointLimits& lim = limits[j];
    const double clamped = std::clamp(out.position_rad[j], lim.lower_rad, lim.upper_rad);
    if (clamped != out.position_rad[j]) ++out.clamped_joints;
    out.position_rad[j] = clamped;
  }
}

void write_legs(const LegAngles& legs, std::array<double, robot::kNumJoints>& q) {
  for (std::size_t i = 0; i < kLeftLeg.size(); ++i) q[index(kLeftLeg[i])] = legs.left_rad[i];
  for (std::size_t i = 0; i < kRightLeg.size(); ++i) q[index(kRightLeg[i])] = legs.right_rad[i + 1];
}

LegAngles read_legs(const std::array<double, robot::kNumJoints>& q) {
  LegAngles legs;
  for (std::size_t i = 0; i < kLeftLeg.size(); ++i) legs.left_rad[i] = q[index(kLeftLeg[i])];
  legs.right_rad[0] = q[index(Joint::kLHipYawPitch)];
  for (std::size_t i = 0; i < kRightLeg.size(); ++i) legs.right_rad[i + 1] = q[index(kRightLeg[i])];
  return legs;
}

}  // namespace naoloop::walk
