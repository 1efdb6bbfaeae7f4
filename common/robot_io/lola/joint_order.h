// LoLA's joint order and the project's wire order (robot/nao_joints.h): the one place they meet.
//
// LoLA sends and expects every 25-value joint array (Position, Stiffness, Current, Temperature,
// Status) in this order: HeadYaw, HeadPitch, LShoulderPitch, LShoulderRoll, LElbowYaw, LElbowRoll,
// LWristYaw, LHipYawPitch, LHipRoll, LHipPitch, LKneePitch, LAnklePitch, LAnkleRoll, RHipRoll,
// RHipPitch, RKneePitch, RAnklePitch, RAnkleRoll, RShoulderPitch, RShoulderRoll, RElbowYaw,
// RElbowRoll, RWristYaw, LHand, RHand. The map is built by joint name from robot::kJointNames, so
// it stays right whatever order the wire uses; the codecs call nothing else to reorder.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "platform/robot/nao_joints.h"

namespace naoloop::lola {

inline constexpr std::size_t kNumJoints = 25;
static_assert(kNumJoints == robot::kNumJoints, "LoLA and the wire both carry 25 joints");

inline constexpr std::array<std::string_view, kNumJoints> kLolaJointNames = {
    "HeadYaw",    "HeadPitch",   "LShoulderPitch", "LShoulderRoll",  "LElbowYaw",
    "LElbowRoll", "LWristYaw",   "LHipYawPitch",   "LHipRoll",       "LHipPitch",
    "LKneePitch", "LAnklePitch", "LAnkleRoll",     "RHipRoll",       "RHipPitch",
    "RKneePitch", "RAnklePitch", "RAnkleRoll",     "RShoulderPitch", "RShoulderRoll",
    "RElbowYaw",  "RElbowRoll",  "RWristYaw",      "LHand",          "RHand",
};

// wire_index_of_lola()[k]: the wire index of LoLA's k-th joint.
const std::array<std::size_t, kNumJoints>& wire_index_of_lola();

// A joint array in LoLA's order rearranged into wire order, and back.
template <typename T>
std::array<T, kNumJoints> lola_to_wire(const std::array<T, kNumJoints>& lola) {
  std::array<T, kNumJoints> wire{};
  const auto& map = wire_index_of_lola();
  for (std::size_t k = 0; k < kNumJoints; ++k) wire[map[k]] = lola[k];
  return wire;
}

template <typename T>
std::array<T, kNumJoints> wire_to_lola(const std::array<T, kNumJoints>& wire) {
  std::array<T, kNumJoints> lola{};
  const auto& map = wire_index_of_lola();
  for (std::size_t k = 0; k < kNumJoints; ++k) lola[k] = wire[map[k]];
  return lola;
}

}  // namespace naoloop::lola
