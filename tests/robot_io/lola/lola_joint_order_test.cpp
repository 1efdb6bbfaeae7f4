#include <gtest/gtest.h>

#include "robot_io/lola/joint_order.h"

namespace naoloop::lola {
namespace {

TEST(LolaJointOrder, EachLolaSlotLandsOnTheWireJointOfItsName) {
  std::array<int, kNumJoints> lola{};
  for (std::size_t k = 0; k < kNumJoints; ++k) lola[k] = static_cast<int>(k);
  const auto wire = lola_to_wire(lola);
  for (std::size_t k = 0; k < kNumJoints; ++k) {
    const auto w = robot::joint_index(kLolaJointNames[k]);
    ASSERT_TRUE(w.has_value()) << kLolaJointNames[k];
    EXPECT_EQ(wire[*w], static_cast<int>(k)) << kLolaJointNames[k];
  }
  // Spot checks against LoLA's documented order.
  EXPECT_EQ(wire[robot::index(robot::Joint::kLHipYawPitch)], 7);
  EXPECT_EQ(wire[robot::index(robot::Joint::kRHipRoll)], 13);
  EXPECT_EQ(wire[robot::index(robot::Joint::kRShoulderPitch)], 18);
  EXPECT_EQ(wire[robot::index(robot::Joint::kRHand)], 24);
}

TEST(LolaJointOrder, WireToLolaUndoesLolaToWire) {
  std::array<double, kNumJoints> wire{};
  for (std::size_t i = 0; i < kNumJoints; ++i) wire[i] = 0.1 * static_cast<double>(i) - 1.0;
  EXPECT_EQ(lola_to_wire(wire_to_lola(wire)), wire);
  EXPECT_EQ(wire_to_lola(lola_to_wire(wire)), wire);
  const auto lola = wire_to_lola(wire);
  for (std::size_t k = 0; k < kNumJoints; ++k) {
    EXPECT_EQ(lola[k], wire[*robot::joint_index(kLolaJointNames[k])]) << kLolaJointNames[k];
  }
}

TEST(LolaJointOrder, TheMapIsAPermutation) {
  std::array<bool, kNumJoints> seen{};
  for (std::size_t w : wire_index_of_lola()) {
    ASSERT_LT(w, kNumJoints);
    EXPECT_FALSE(seen[w]);
    seen[w] = true;
  }
}

}  // namespace
}  // namespace naoloop::lola
