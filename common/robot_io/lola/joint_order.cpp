#include "robot_io/lola/joint_order.h"

#include <stdexcept>
#include <string>

namespace naoloop::lola {
namespace {

std::array<std::size_t, kNumJoints> build_map() {
  std::array<std::size_t, kNumJoints> map{};
  std::array<bool, kNumJoints> used{};
  for (std::size_t k = 0; k < kNumJoints; ++k) {
    const auto wire = robot::joint_index(kLolaJointNames[k]);
    if (!wire || used[*wire]) {
      throw std::logic_error("LoLA joint " + std::string(kLolaJointNames[k]) +
                             " has no wire joint of its own");
    }
    used[*wire] = true;
    map[k] = *wire;
  }
  return map;
}

}  // namespace

const std::array<std::size_t, kNumJoints>& wire_index_of_lola() {
  static const std::array<std::size_t, kNumJoints> map = build_map();
  return map;
}

}  // namespace naoloop::lola
