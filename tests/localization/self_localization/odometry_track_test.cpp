// Each frame is moved by the odometry of its own time (the newest pose at or before its exposure),
// and a restart of the engine between two frames' poses is reported once, to the frame after it.
#include "self_localization/odometry_track.h"

#include <gtest/gtest.h>

namespace naoloop::self_localization {
namespace {

TEST(OdometryTrack, AFrameTakesTheNewestPoseAtOrBeforeItsExposure) {
  OdometryTrack track;
  EXPECT_FALSE(track.take_for_frame(100).has_value());
  track.add(100, 1, "preview", {0.1, 0.0, 0.0});
  track.add(200, 2, "preview", {0.2, 0.0, 0.0});
  track.add(300, 3, "preview", {0.3, 0.0, 0.0});
  EXPECT_TRUE(track.covers(300));
  EXPECT_FALSE(track.covers(301));
  const auto at = track.take_for_frame(250);
  ASSERT_TRUE(at.has_value());
  EXPECT_DOUBLE_EQ(at->since_start.x_m, 0.2);
  EXPECT_FALSE(at->restarted);
  const auto early = track.take_for_frame(50);  // before every sample kept: the oldest one
  ASSERT_TRUE(early.has_value());
  EXPECT_DOUBLE_EQ(early->since_start.x_m, 0.2);
}

TEST(OdometryTrack, ARestartIsReportedToTheFrameAfterItOnce) {
  OdometryTrack track;
  track.add(100, 10, "walk2014", {1.0, 0.0, 0.0});
  ASSERT_FALSE(track.take_for_frame(100)->restarted);
  track.add(200, 11, "walk2014", {1.1, 0.0, 0.0});
  track.add(300, 1, "walk2014", {0.0, 0.0, 0.0});  // the cycle went back: started again
  track.add(400, 2, "walk2014", {0.05, 0.0, 0.0});
  const auto before = track.take_for_frame(250);
  ASSERT_TRUE(before.has_value());
  EXPECT_FALSE(before->restarted);
  const auto after = track.take_for_frame(400);
  ASSERT_TRUE(after.has_value());
  EXPECT_TRUE(after->restarted);
  EXPECT_DOUBLE_EQ(after->since_start.x_m, 0.05);
  track.add(500, 1, "preview", {0.0, 0.0, 0.0});  // another engine
  track.add(600, 2, "preview", {0.1, 0.0, 0.0});
  EXPECT_TRUE(track.take_for_frame(600)->restarted);
  track.add(700, 3, "preview", {0.2, 0.0, 0.0});
  EXPECT_FALSE(track.take_for_frame(700)->restarted);
  EXPECT_EQ(track.restarts(), 2u);
}

TEST(OdometryTrack, ASampleOlderThanTheLastIsDropped) {
  OdometryTrack track;
  track.add(200, 2, "preview", {0.2, 0.0, 0.0});
  track.add(100, 1, "preview", {9.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(track.take_for_frame(1000)->since_start.x_m, 0.2);
}

}  // namespace
}  // namespace naoloop::self_localization
