#include "behaviour_control/behaviour_wire.h"

#include <gtest/gtest.h>

#include <cmath>

namespace naoloop::behaviour_control {
namespace {

msg::TeamDecision decision_of(int player) {
  msg::TeamDecision d;
  d.player(static_cast<std::uint8_t>(player));
  for (auto& r : d.role_of_player()) r = msg::TEAM_ROLE_NONE;
  return d;
}

TEST(BehaviourWire, TheTeamBallLiesBehindTheLeadersTargetInPlaying) {
  msg::TeamDecision d = decision_of(3);
  d.role_of_player()[2] = msg::TEAM_ROLE_LEADER;
  // The Leader's place 0.2 m behind a ball at (1, 1) on the line to the goal (4.5, 0).
  const double heading = std::atan2(-1.0, 3.5);
  d.target_of_player()[2].x_m(1.0 - 0.2 * std::cos(heading));
  d.target_of_player()[2].y_m(1.0 - 0.2 * std::sin(heading));
  d.target_of_player()[2].theta_rad(heading);
  d.role_of_player()[3] = msg::TEAM_ROLE_DEFENDER;
  d.target_of_player()[3].x_m(-3.0);
  d.role_of_player()[5] = msg::TEAM_ROLE_PALANG;
  d.target_of_player()[5].x_m(2.02);
  d.target_of_player()[5].y_m(-1.2);
  std::string why;
  const auto v = decision_from_wire(d, true, 0.2, &why);
  ASSERT_TRUE(v.has_value()) << why;
  EXPECT_EQ(v->player, 3);
  EXPECT_EQ(v->order.role, team::Role::kDefender);
  EXPECT_EQ(v->order.target.x_m, -3.0);
  EXPECT_TRUE(v->ball.known);
  EXPECT_NEAR(v->ball.x_m, 1.0, 1e-12);
  EXPECT_NEAR(v->ball.y_m, 1.0, 1e-12);
  EXPECT_TRUE(v->order.palang_assigned);
  EXPECT_EQ(v->order.palang_post.y_m, -1.2);
  // Outside PLAYING the Leader's target is its kick-off spot: no ball.
  EXPECT_FALSE(decision_from_wire(d, false, 0.2, &why)->ball.known);
}

TEST(BehaviourWire, RefusesADecisionForNoPlayerOrWithATargetThatIsNoNumber) {
  std::string why;
  EXPECT_FALSE(decision_from_wire(decision_of(0), true, 0.2, &why).has_value());
  EXPECT_NE(why.find("player 0"), std::string::npos);
  msg::TeamDecision d = decision_of(2);
  d.target_of_player()[4].y_m(std::nan(""));
  EXPECT_FALSE(decision_from_wire(d, true, 0.2, &why).has_value());
  EXPECT_NE(why.find("player 4"), std::string::npos);
}

TEST(BehaviourWire, ThePosesSpreadIsTheLargerAxisAndABrokenCovarianceIsRefused) {
  msg::RobotPose p;
  p.pose().x_m(1.0);
  p.covariance({0.09, 0.0, 0.0, 0.0, 0.04, 0.0, 0.0, 0.0, 0.01});
  std::string why;
  const auto e = pose_from_wire(p, &why);
  ASSERT_TRUE(e.has_value()) << why;
  EXPECT_NEAR(e->position_std_m, 0.3, 1e-12);
  EXPECT_NEAR(e->heading_std_rad, 0.1, 1e-12);
  p.covariance({0.01, 0.05, 0.0, 0.05, 0.01, 0.0, 0.0, 0.0, 0.01});  // correlation beyond 1
  EXPECT_FALSE(pose_from_wire(p, &why).has_value());
  p.covariance({0.01, 0.0, 0.0, 0.0, -0.01, 0.0, 0.0, 0.0, 0.01});
  EXPECT_FALSE(pose_from_wire(p, &why).has_value());
}

TEST(BehaviourWire, AStandRequestCarriesNoSpeedsAndAKickNamesItsFoot) {
  behaviour::WalkCommand c;
  c.forward_mps = 0.2;  // ignored: not walking
  const msg::WalkRequest stand = walk_request_to_wire(c, "nao-1", 7, 11);
  EXPECT_EQ(stand.mode(), msg::MOTION_STAND);
  EXPECT_EQ(stand.forward_mps(), 0.0);
  EXPECT_EQ(stand.request_id(), 7u);
  c.motion = behaviour::Motion::kKick;
  c.kick_foot = behaviour::KickFoot::kRight;
  const msg::WalkRequest kick = walk_request_to_wire(c, "nao-1", 8, 12);
  EXPECT_EQ(kick.mode(), msg::MOTION_KICK);
  EXPECT_EQ(kick.kick_foot(), msg::KICK_RIGHT);
}

}  // namespace
}  // namespace naoloop::behaviour_control
