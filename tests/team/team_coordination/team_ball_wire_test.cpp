// naoloop-team's teammates' ball for its localization: unknown when no teammate told one or when
// it is older than kTeamBallKnownFor_s; its spread the teammates' errors grown with its age; and
// the ball estimates the team takes in are checked.
#include <gtest/gtest.h>

#include <cmath>

#include "team/team_coordination/team_wire.h"

namespace naoloop::team_coordination {
namespace {

TEST(TeamBallWire, NoTeammatesBallIsUnknown) {
  const msg::BallEstimate m = team_ball_to_wire(std::nullopt, "nao-2", 5);
  EXPECT_EQ(m.robot_id(), "nao-2");
  EXPECT_EQ(m.stamp_ns(), 5u);
  EXPECT_FALSE(m.known());
  EXPECT_GE(m.age_s(), 1e9);
}

TEST(TeamBallWire, AFreshBallIsKnownWithTheTeammatesErrorGrownByItsAge) {
  const msg::BallEstimate fresh = team_ball_to_wire(team_robot::TeammateBall{4, 1.5, -0.5, 0.0}, "nao-2", 7);
  EXPECT_TRUE(fresh.known());
  EXPECT_DOUBLE_EQ(fresh.x_m(), 1.5);
  EXPECT_DOUBLE_EQ(fresh.y_m(), -0.5);
  EXPECT_DOUBLE_EQ(fresh.covariance_m2()[0], kTeamBallStddev_m * kTeamBallStddev_m);
  EXPECT_DOUBLE_EQ(fresh.covariance_m2()[1], 0.0);
  const msg::BallEstimate older = team_ball_to_wire(team_robot::TeammateBall{4, 1.5, -0.5, 2.0}, "nao-2", 7);
  EXPECT_TRUE(older.known());
  EXPECT_DOUBLE_EQ(std::sqrt(older.covariance_m2()[3]), kTeamBallStddev_m + 2.0 * kTeamBallDrift_mps);
  const msg::BallEstimate stale =
      team_ball_to_wire(team_robot::TeammateBall{4, 1.5, -0.5, kTeamBallKnownFor_s + 0.1}, "nao-2", 7);
  EXPECT_FALSE(stale.known());
}

TEST(TeamBallWire, ABallEstimateThatIsNotOneIsNotUsed) {
  msg::BallEstimate b;
  b.x_m(1.0);
  b.age_s(0.5);
  EXPECT_TRUE(ball_estimate_usable(b));
  b.y_m(std::nan(""));
  EXPECT_FALSE(ball_estimate_usable(b));
  b.y_m(0.0);
  b.age_s(-1.0);
  EXPECT_FALSE(ball_estimate_usable(b));
}

}  // namespace
}  // namespace naoloop::team_coordination
