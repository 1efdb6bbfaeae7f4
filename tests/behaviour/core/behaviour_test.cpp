#include "behaviour/core/behaviour.h"

#include <gtest/gtest.h>

#include <cmath>

#include "behaviour/core/ball_play.h"
#include "behaviour/core/keeper.h"

namespace naoloop::behaviour {
namespace {

using team::GameState;
using team::Role;

BehaviourInput input(Role role, GameState state, team::Pose2 own, team::Pose2 target) {
  BehaviourInput in;
  in.own = {own, 0.05, 0.05};
  in.order.role = role;
  in.order.target = target;
  in.game.state = state;
  in.game.secs_since_playing = state == GameState::kPlaying ? 30.0 : 0.0;
  return in;
}

TEST(Behaviour, StandsInInitialSetAndFinished) {
  for (GameState s : {GameState::kInitial, GameState::kSet, GameState::kFinished}) {
    Behaviour b;
    const BehaviourOutput out = b.step(input(Role::kDefender, s, {-3, 0, 0}, {0, 0, 0}), 0.0);
    EXPECT_EQ(out.command.motion, Motion::kStand) << team::game_state_name(s);
    EXPECT_EQ(out.action, Action::kStand);
  }
}

TEST(Behaviour, StandsWhenPenalisedWithoutARoleOrLost) {
  Behaviour b;
  BehaviourInput in = input(Role::kDefender, GameState::kPlaying, {-3, 0, 0}, {0, 0, 0});
  EXPECT_EQ(b.step(in, 0.0).command.motion, Motion::kWalk);
  in.game.penalised = true;
  EXPECT_EQ(b.step(in, 0.1).command.motion, Motion::kStand);
  in.game.penalised = false;
  in.order.role = Role::kNone;
  EXPECT_EQ(b.step(in, 0.2).command.motion, Motion::kStand);
  in.order.role = Role::kDefender;
  in.own.position_std_m = 1.5;
  EXPECT_EQ(b.step(in, 0.3).command.motion, Motion::kStand);
  in.own.position_std_m = std::nan("");
  EXPECT_EQ(b.step(in, 0.4).command.motion, Motion::kStand);
}

TEST(Behaviour, ReadyWalksToTheKickoffPosition) {
  Behaviour b;
  // On the side line facing the field, the kick-off post ahead and to the left.
  const BehaviourOutput out =
      b.step(input(Role::kDefender, GameState::kReady, {-2, -3, M_PI / 2}, {-3, 0.34, 0}), 0.0);
  EXPECT_EQ(out.action, Action::kGoToPost);
  EXPECT_GT(out.command.forward_mps, 0.0);
  EXPECT_GT(out.command.turn_rad_s, 0.0);
  // At the post: stands there.
  EXPECT_EQ(b.step(input(Role::kDefender, GameState::kReady, {-3, 0.3, 0.05}, {-3, 0.34, 0}), 1.0).action,
            Action::kAtPost);
}

// The commands integrated at dt 0.1 s (speeds in the robot frame): from the side line, facing away
// from the post, the robot turns, walks, aligns and ends standing at its post with its heading.
TEST(Behaviour, ReachesItsPostAndStandsThere) {
  Behaviour b;
  const team::Pose2 post{-2.2, -0.64, 0.3};
  BehaviourInput in = input(Role::kDefender, GameState::kReady, {-1.0, -3.0, -M_PI / 2}, post);
  BehaviourOutput out;
  int steps = 0;
  for (; steps < 1000; ++steps) {
    out = b.step(in, 0.1 * steps);
    if (out.action == Action::kAtPost) break;
    const WalkCommand& c = out.command;
    team::Pose2& p = in.own.pose;
    p.x_m += 0.1 * (std::cos(p.theta_rad) * c.forward_mps - std::sin(p.theta_rad) * c.left_mps);
    p.y_m += 0.1 * (std::sin(p.theta_rad) * c.forward_mps + std::cos(p.theta_rad) * c.left_mps);
    p.theta_rad += 0.1 * c.turn_rad_s;
  }
  ASSERT_EQ(out.action, Action::kAtPost) << "after " << steps << " steps";
  EXPECT_LT(std::hypot(in.own.pose.x_m - post.x_m, in.own.pose.y_m - post.y_m), GoToParameters{}.arrive_m);
  EXPECT_LT(std::abs(std::remainder(in.own.pose.theta_rad - post.theta_rad, 2 * M_PI)),
            GoToParameters{}.heading_tolerance_rad);
  // 2.6 m at up to 0.3 m/s, with the turns: well under a minute.
  EXPECT_LT(steps, 300);
  // Standing there, it stays standing.
  EXPECT_EQ(b.step(in, 0.1 * steps + 0.1).command.motion, Motion::kStand);
}

TEST(Behaviour, FieldPlayersWalkToTheirPostInPlaying) {
  for (Role r : {Role::kDefender, Role::kSupporter, Role::kLeader2, Role::kPalang}) {
    Behaviour b;
    const BehaviourOutput out = b.step(input(r, GameState::kPlaying, {0, 0, 0}, {2, 0, 0}), 0.0);
    EXPECT_EQ(out.action, Action::kGoToPost) << team::role_name(r);
    EXPECT_DOUBLE_EQ(out.command.forward_mps, WalkLimits{}.max_forward_mps);
  }
}

TEST(Behaviour, TheKeeperKeepsTheLineBetweenBallAndGoal) {
  Behaviour b;
  BehaviourInput in = input(Role::kGoalKeeper, GameState::kPlaying, {-4.2, 0, 0}, {-4.2, 0, 0});
  in.ball = {true, -1.0, 2.0, 0.5};
  const team::Pose2 place = keeper_place(in.ball, {}, {});
  const BehaviourOutput out = b.step(in, 0.0);
  EXPECT_EQ(out.action, Action::kKeepGoal);
  EXPECT_GT(out.command.left_mps, 0.0);  // the place is to its left (the ball is on the left)
  in.own.pose = place;
  EXPECT_EQ(b.step(in, 0.1).action, Action::kAtPost);
}

TEST(Behaviour, TheLeaderPlaysTheBallTowardsTheGoal) {
  Behaviour b;
  BehaviourInput in = input(Role::kLeader, GameState::kPlaying, {-0.18, -0.05, 0}, {-0.2, 0, 0});
  in.ball = {true, 0.0, 0.0, 0.2};
  EXPECT_EQ(b.step(in, 0.0).command.motion, Motion::kKick);
  // One request, one kick: it stands while the engine kicks.
  const BehaviourOutput during = b.step(in, 1.0);
  EXPECT_EQ(during.command.motion, Motion::kStand);
  EXPECT_EQ(during.action, Action::kKick);
  EXPECT_EQ(b.step(in, 0.0 + BallParameters{}.kick_hold_s + 0.1).command.motion, Motion::kKick);
}

TEST(Behaviour, TheLeaderWithoutARecentBallGoesToTheTeamsTarget) {
  Behaviour b;
  BehaviourInput in = input(Role::kLeader, GameState::kPlaying, {0, 0, 0}, {2, 0, 0});
  in.ball = {true, -3.0, 0.0, 10.0};  // seen 10 s ago
  EXPECT_EQ(b.step(in, 0.0).action, Action::kGoToPost);
}

TEST(Behaviour, AtOurKickoffTheLeaderPassesToThePalangsPost) {
  const team::Pose2 palang{2.02, -1.2, 0.0};
  const TeamBall ball{true, 0.0, 0.0, 0.0};
  const team::Pose2 behind = behind_ball_pose(ball, palang.x_m, palang.y_m, 0.2);
  BehaviourInput in = input(Role::kLeader, GameState::kPlaying, behind, {0, 0, 0});
  in.ball = ball;
  in.order.palang_assigned = true;
  in.order.palang_post = palang;
  in.game.our_kickoff = true;
  in.game.secs_since_playing = 1.0;
  BehaviourParameters p;
  p.ball.kick = false;  // see the direction it walks
  Behaviour dribbler(p);
  const BehaviourOutput pass = dribbler.step(in, 0.0);
  EXPECT_EQ(pass.action, Action::kDribble);
  EXPECT_NEAR(pass.command.turn_rad_s, 0.0, 1e-9);  // already facing the Palang's post
  // After the Palang's window the same pose is not lined up for the goal: it goes behind the ball.
  in.game.secs_since_playing = 20.0;
  EXPECT_EQ(dribbler.step(in, 1.0).action, Action::kGoBehindBall);
}

TEST(Behaviour, AtTheirKickoffTheLeaderWaitsOutsideTheCentreCircle) {
  Behaviour b;
  BehaviourInput in = input(Role::kLeader, GameState::kPlaying, {-2, 0, 0}, {-0.2, 0, 0});
  in.ball = {true, 0.0, 0.0, 0.0};
  in.game.our_kickoff = false;
  in.game.secs_since_playing = 2.0;
  const double outside_m = 0.75 + 0.2;
  in.own.pose = {-outside_m, 0.0, 0.0};
  EXPECT_EQ(b.step(in, 0.0).action, Action::kAtPost);
  in.game.secs_since_playing = 10.5;  // lined up behind the ball: now it walks in
  EXPECT_EQ(b.step(in, 1.0).action, Action::kDribble);
}

TEST(Behaviour, ThePalangTakesThePassOnceTheBallComesNear) {
  BehaviourParameters p;
  p.ball.kick = false;
  Behaviour b(p);
  BehaviourInput in = input(Role::kPalang, GameState::kPlaying, {2.0, -1.2, 0.5}, {2.02, -1.2, 0.5});
  in.game.our_kickoff = true;
  in.game.secs_since_playing = 3.0;
  in.ball = {true, 0.2, 0.0, 0.0};  // still near the centre
  EXPECT_EQ(b.step(in, 0.0).action, Action::kAtPost);
  in.ball = {true, 1.6, -1.0, 0.0};  // the pass arrives: 0.45 m away, the robot behind it
  const BehaviourOutput out = b.step(in, 1.0);
  EXPECT_TRUE(out.action == Action::kGoBehindBall || out.action == Action::kDribble ||
              out.action == Action::kGoAroundBall)
      << action_name(out.action);
}

}  // namespace
}  // namespace naoloop::behaviour
