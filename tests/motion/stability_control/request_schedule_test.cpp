#include "motion/stability_control/request_schedule.h"

#include <gtest/gtest.h>

namespace naoloop::stability_control {
namespace {

msg::WalkRequest request(std::uint32_t id, std::uint64_t start_cycle, double forward_mps = 0.0) {
  msg::WalkRequest r;
  r.request_id(id);
  r.start_cycle(start_cycle);
  r.mode(msg::MOTION_WALK);
  r.forward_mps(forward_mps);
  return r;
}

TEST(RequestSchedule, RequestsApplyAtTheirStartCycleInOrder) {
  RequestSchedule schedule;
  schedule.add(request(3, 500, 0.15));
  schedule.add(request(1, 0));
  schedule.add(request(2, 250));
  auto due = schedule.due(0);
  ASSERT_EQ(due.size(), 1u);
  EXPECT_EQ(due[0].request_id(), 1u);
  EXPECT_TRUE(schedule.due(249).empty());
  due = schedule.due(250);
  ASSERT_EQ(due.size(), 1u);
  EXPECT_EQ(due[0].request_id(), 2u);
  due = schedule.due(10000);  // a late frame: everything overdue, oldest first
  ASSERT_EQ(due.size(), 1u);
  EXPECT_EQ(due[0].request_id(), 3u);
  EXPECT_EQ(schedule.pending(), 0u);
}

TEST(RequestSchedule, RequestsOfOneCycleApplyInRequestIdOrderAndARepeatIsIgnored) {
  RequestSchedule schedule;
  schedule.add(request(7, 100));
  schedule.add(request(5, 100));
  schedule.add(request(7, 100));
  const auto due = schedule.due(100);
  ASSERT_EQ(due.size(), 2u);
  EXPECT_EQ(due[0].request_id(), 5u);
  EXPECT_EQ(due[1].request_id(), 7u);
}

}  // namespace
}  // namespace naoloop::stability_control
