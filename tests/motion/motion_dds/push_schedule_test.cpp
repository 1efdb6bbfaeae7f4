// When a push applies: at its start cycle, in push_id order; late ones refused in lockstep only.
#include "robot/sensing/push_schedule.h"

#include <gtest/gtest.h>

namespace naoloop::sensing {
namespace {

msg::PushCommand push(std::uint32_t id, std::uint64_t start_cycle) {
  msg::PushCommand p;
  p.robot_id("nao-1");
  p.push_id(id);
  p.start_cycle(start_cycle);
  p.body("torso");
  p.duration_s(0.1);
  return p;
}

std::vector<std::uint32_t> ids(const std::vector<msg::PushCommand>& pushes) {
  std::vector<std::uint32_t> out;
  for (const auto& p : pushes) out.push_back(p.push_id());
  return out;
}

TEST(PushSchedule, APushAppliesExactlyAtItsStartCycleInPushIdOrder) {
  PushSchedule schedule(PushTiming::kLockstep);
  schedule.add(push(3, 250));
  schedule.add(push(1, 250));
  schedule.add(push(2, 400));
  for (std::uint64_t c = 0; c < 250; ++c) {
    const auto due = schedule.due(c);
    EXPECT_TRUE(due.apply.empty()) << "cycle " << c;
    EXPECT_TRUE(due.late.empty()) << "cycle " << c;
  }
  EXPECT_EQ(ids(schedule.due(250).apply), (std::vector<std::uint32_t>{1, 3}));
  EXPECT_EQ(schedule.pending(), 1u);
  EXPECT_TRUE(schedule.due(399).apply.empty());
  EXPECT_EQ(ids(schedule.due(400).apply), (std::vector<std::uint32_t>{2}));
  EXPECT_EQ(schedule.pending(), 0u);
}

TEST(PushSchedule, ALockstepRobotRefusesALatePushAndARealtimeRobotAppliesItAtOnce) {
  PushSchedule lockstep(PushTiming::kLockstep);
  lockstep.add(push(1, 10));
  const auto lock_due = lockstep.due(11);
  EXPECT_TRUE(lock_due.apply.empty());
  EXPECT_EQ(ids(lock_due.late), (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(lockstep.pending(), 0u);

  PushSchedule realtime(PushTiming::kRealtime);
  realtime.add(push(1, 10));
  const auto rt_due = realtime.due(11);
  EXPECT_EQ(ids(rt_due.apply), (std::vector<std::uint32_t>{1}));
  EXPECT_TRUE(rt_due.late.empty());
}

TEST(PushSchedule, StartCycleZeroMeansAtTheNextStepForEitherClock) {
  for (const PushTiming timing : {PushTiming::kLockstep, PushTiming::kRealtime}) {
    PushSchedule schedule(timing);
    schedule.add(push(7, 0));
    const auto due = schedule.due(123);
    EXPECT_EQ(ids(due.apply), (std::vector<std::uint32_t>{7}));
    EXPECT_TRUE(due.late.empty());
  }
}

}  // namespace
}  // namespace naoloop::sensing
