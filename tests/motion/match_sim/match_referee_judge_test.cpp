// Where the referee puts a penalised robot back, and the judge leaving a penalised robot out of play.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "motion/match_sim/match_judge.h"
#include "motion/match_sim/match_referee.h"

namespace naoloop::match_sim {
namespace {

TEST(MatchReferee, TheReentryPointIsOnTheTouchlineFartherFromTheBallLevelWithOurPenaltyMark) {
  const match_world::FieldPose left = penalty_reentry_point(-1.0, {});
  EXPECT_DOUBLE_EQ(left.x_m, -3.2);
  EXPECT_DOUBLE_EQ(left.y_m, 3.0);
  EXPECT_DOUBLE_EQ(left.heading_rad, -M_PI / 2);  // facing into the field
  const match_world::FieldPose right = penalty_reentry_point(0.5, {});
  EXPECT_DOUBLE_EQ(right.y_m, -3.0);
  EXPECT_DOUBLE_EQ(right.heading_rad, M_PI / 2);
}

TEST(MatchReferee, ARobotStandingOnThePointSendsTheNextOneFurtherFromTheHalfwayLine) {
  const match_world::FieldPose second = penalty_reentry_point(-1.0, {{-3.2, 2.95}, {1.0, 0.0}});
  EXPECT_NEAR(second.x_m, -3.6, 1e-12);
  EXPECT_DOUBLE_EQ(second.y_m, 3.0);
  const match_world::FieldPose third = penalty_reentry_point(-1.0, {{-3.2, 3.0}, {-3.62, 3.0}});
  EXPECT_NEAR(third.x_m, -4.0, 1e-12);
}

// A truth of one robot standing at (x, 0).
match_world::WorldTruth truth_at(double time_s, double x_m) {
  match_world::WorldTruth t;
  t.time_s = time_s;
  physics::GroundTruth g;
  g.torso_in_world = Eigen::Isometry3d::Identity();
  g.torso_in_world.translation() = Eigen::Vector3d(x_m, 0.0, 0.3);
  t.robots.push_back(g);
  return t;
}

TEST(MatchJudge, APenalisedRobotsPosesCountOverallButNotInPlay) {
  MatchJudge judge(1);
  std::map<std::uint64_t, ImageInstant> instants;
  for (int k = 0; k < 20; ++k) {
    const double time_s = 0.1 * k;
    const bool penalised = k >= 10;
    judge.on_cycle(truth_at(time_s, 0.0), true, {penalised});
    instants[static_cast<std::uint64_t>(k + 1)] = {static_cast<std::uint64_t>(k), time_s,
                                                   truth_at(time_s, 0.0)};
    msg::RobotPose pose;
    pose.stamp_ns(static_cast<std::uint64_t>(k + 1));
    pose.pose().x_m(penalised ? 3.0 : 0.1);  // 0.1 m off in play, 3 m while penalised
    judge.on_pose(1, pose, instants);
  }
  const RobotVerdict v = judge.verdict().robots[0];
  EXPECT_NEAR(v.rmse_m, 0.1, 1e-12);
  EXPECT_NEAR(v.rmse_all_m, std::sqrt((10 * 0.01 + 10 * 9.0) / 20), 1e-12);
}

}  // namespace
}  // namespace naoloop::match_sim
