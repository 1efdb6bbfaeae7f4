// The NAO's 25 joints and their order on the wire.
//
// This is the one place the joint order is written down. It is NAOqi's body order. The NAO has one
// motor and one encoder for both HipYawPitch joints, so the body has 25 joints, not 26:
// `LHipYawPitch` is the shared HipYawPitch reading, and a kinematic model with a separate
// `RHipYawPitch` joint takes the same angle for it (see kHipYawPitchMirror).
// All angles are in radians, in the URDF / NAOqi sign convention.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace naoloop::robot {

enum class Joint : std::size_t {
  kHeadYaw,
  kHeadPitch,
  kLShoulderPitch,
  kLShoulderRoll,
  kLElbowYaw,
  kLElbowRoll,
  kLWristYaw,
  kLHipYawPitch,
  kLHipRoll,
  kLHipPitch,
  kLKneePitch,
  kLAnklePitch,
  kLAnkleRoll,
  kRHipRoll,
  kRHipPitch,
  kRKneePitch,
  kRAnklePitch,
  kRAnkleRoll,
  kRShoulderPitch,
  kRShoulderRoll,
  kRElbowYaw,
  kRElbowRoll,
  kRWristYaw,
  kLHand,
  kRHand,
};

inline constexpr std::size_t kNumJoints = 25;

inline constexpr std::array<std::string_view, kNumJoints> kJointNames = {
    "HeadYaw",    "HeadPitch",   "LShoulderPitch", "LShoulderRoll",  "LElbowYaw",
    "LElbowRoll", "LWristYaw",   "LHipYawPitch",   "LHipRoll",       "LHipPitch",
    "LKneePitch", "LAnklePitch", "LAnkleRoll",     "RHipRoll",       "RHipPitch",
    "RKneePitch", "RAnklePitch", "RAnkleRoll",     "RShoulderPitch", "RShoulderRoll",
    "RElbowYaw",  "RElbowRoll",  "RWristYaw",      "LHand",          "RHand",
};

// The URDF joint that has no encoder of its own: it always equals LHipYawPitch.
inline constexpr std::string_view kHipYawPitchMirror = "RHipYawPitch";

constexpr std::size_t index(Joint j) { return static_cast<std::size_t>(j); }
constexpr std::string_view name(Joint j) { return kJointNames[index(j)]; }

// Index of a joint by its name; nullopt for an unknown name.
std::optional<std::size_t> joint_index(std::string_view joint_name);

// Upper and lower mechanical limits in radians (from the NAO's published limits).
struct JointLimits {
  double lower_rad;
  double upper_rad;
};
JointLimits joint_limits(Joint j);

// A standing NAO's joint angles (radians, wire order): knees slightly bent, arms down.
std::array<double, kNumJoints> standing_pose_rad();

}  // namespace naoloop::robot
