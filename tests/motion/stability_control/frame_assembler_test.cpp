#include "motion/stability_control/frame_assembler.h"

#include <gtest/gtest.h>

namespace naoloop::stability_control {
namespace {

msg::JointState joints(std::uint64_t seq) {
  msg::JointState m;
  m.sequence_number(seq);
  m.stamp_ns(1000 + seq);
  return m;
}
msg::InertialState inertial(std::uint64_t seq) {
  msg::InertialState m;
  m.sequence_number(seq);
  return m;
}
msg::FootPressure feet(std::uint64_t seq) {
  msg::FootPressure m;
  m.sequence_number(seq);
  return m;
}

TEST(FrameAssembler, AFrameIsCompleteOnlyWithAllThreeTopicsInAnyOrder) {
  FrameAssembler a;
  a.add(feet(5), 1);
  EXPECT_FALSE(a.take_newest());
  a.add(joints(5), 2);
  EXPECT_FALSE(a.take_newest());
  a.add(inertial(5), 3);
  const auto frame = a.take_newest();
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->sequence_number, 5u);
  EXPECT_EQ(frame->joints.stamp_ns(), 1005u);
  EXPECT_EQ(frame->completed_ns, 3u);
  EXPECT_FALSE(a.take_newest()) << "taken once";
}

TEST(FrameAssembler, TakesTheNewestCompleteFrameAndCountsTheOlderOnesSkipped) {
  FrameAssembler a;
  for (std::uint64_t s = 1; s <= 3; ++s) {
    a.add(joints(s), s);
    a.add(inertial(s), s);
    a.add(feet(s), s);
  }
  a.add(joints(4), 4);  // incomplete, newer
  std::uint64_t skipped = 0;
  const auto frame = a.take_newest(&skipped);
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->sequence_number, 3u);
  EXPECT_EQ(skipped, 2u);
  a.add(inertial(4), 5);
  a.add(feet(4), 5);
  const auto next = a.take_newest(&skipped);
  ASSERT_TRUE(next) << "the newer partial frame was kept";
  EXPECT_EQ(next->sequence_number, 4u);
  EXPECT_EQ(skipped, 0u);
}

TEST(FrameAssembler, KeepsABoundedNumberOfPartialFrames) {
  FrameAssembler a;
  for (std::uint64_t s = 0; s < 1000; ++s) a.add(joints(s), s);  // inertial and feet never arrive
  a.add(inertial(999), 1);
  a.add(feet(999), 1);
  std::uint64_t skipped = 0;
  const auto frame = a.take_newest(&skipped);
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->sequence_number, 999u);
}

TEST(FrameAssembler, KnowsTheNewestSequenceNumberAnySampleCarried) {
  FrameAssembler a;
  EXPECT_EQ(a.newest_seen(), 0u);
  a.add(joints(3), 1);
  a.add(inertial(3), 1);
  a.add(feet(3), 1);
  a.add(feet(4), 2);  // frame 4 has begun to arrive: frame 3 is stale
  ASSERT_TRUE(a.take_newest());
  EXPECT_EQ(a.newest_seen(), 4u);
}

}  // namespace
}  // namespace naoloop::stability_control
