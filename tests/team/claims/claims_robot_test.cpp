// Five claims robots on a perfect channel: one Leader and one assignment for all; a penalised
// Leader's claim passes on; a penalised keeper is replaced by the robot the GameController names;
// a missed claim reaches a robot relayed by another; a proposal takes effect when heard back; the
// budget's share is never exceeded.
#include "team/claims/claims_robot.h"

#include <gtest/gtest.h>

#include <vector>

namespace naoloop::claims {
namespace {

using team::Role;

struct Team {
  std::vector<ClaimsRobot> robots;
  spl::GameControlData gc;
  std::array<team::TeammateState, 6> perception{};
  std::vector<bool> deaf = std::vector<bool>(6, false);  // receives nothing from teammates
  std::array<team::Assignment, 6> decisions{};
  int sent = 0;
  double t = 0.0;
  bool gc_silent = false;  // no GameController packet reaches the robots

  Team() {
    for (int p = 1; p <= 5; ++p) {
      ClaimsRobotConfig c;
      c.player = p;
      robots.emplace_back(c);
    }
    gc.teams[0].team_number = 1;
    gc.teams[1].team_number = 2;
    gc.teams[0].goalkeeper = 1;
    gc.teams[0].message_budget = 1200;
    gc.first_half = false;
    gc.secs_remaining = 120;  // a pace of 2 messages per second per robot
    gc.state = spl::GcState::kPlaying;
    gc.kicking_team = 2;
    const double xs[6] = {0, -4.2, -2.8, 0.3, -1.1, 1.5};
    for (int p = 1; p <= 5; ++p) {
      auto& s = perception[static_cast<std::size_t>(p)];
      s.pose = {xs[p], 0.2 * p, 0.0};
      s.ball_seen = true;
      s.ball_x_m = 0.6;
      s.ball_y_m = 0.0;
      s.ball_age_s = 0.1;
    }
  }
  void penalise(int p, bool on) {
    gc.teams[0].players[static_cast<std::size_t>(p - 1)].penalty = on ? 4 : spl::kPenaltyNone;
  }
  void cycle() {
    if (!gc_silent) {
      for (auto& r : robots) r.on_game_controller(gc, t);
    }
    for (int p = 1; p <= 5; ++p) {
      const auto i = static_cast<std::size_t>(p);
      decisions[i] = robots[i - 1].decide(perception[i], t);
    }
    for (int p = 1; p <= 5; ++p) {
      const auto m = robots[static_cast<std::size_t>(p - 1)].poll_send(t);
      if (!m) continue;
      ++sent;
      for (auto& r : robots) {
        if (!deaf[static_cast<std::size_t>(r.player())] || r.player() == p) r.on_message(*m, t);
      }
    }
    t += 0.1;
  }
  int leaders() const {
    int n = 0;
    for (int p = 1; p <= 5; ++p)
      n +=
          decisions[static_cast<std::size_t>(p)].role_of_player[static_cast<std::size_t>(p)] == Role::kLeader;
    return n;
  }
  bool all_agree(std::vector<int> players) const {
    for (int p : players) {
      if (!decisions[static_cast<std::size_t>(p)].same_tasks(decisions[static_cast<std::size_t>(players[0])]))
        return false;
    }
    return true;
  }
};

TEST(ClaimsRobot, FiveRobotsAgreeOnOneLeaderTheNearestToTheBall) {
  Team team;
  // The first claim goes to the lower player at once; the handover to the nearest waits for its
  // sender's tokens and takes effect 1.5 s after.
  for (int k = 0; k < 80; ++k) team.cycle();
  EXPECT_EQ(team.leaders(), 1);
  EXPECT_TRUE(team.all_agree({1, 2, 3, 4, 5}));
  EXPECT_EQ(team.decisions[3].role_of_player[3], Role::kLeader);  // at x 0.3, the ball at 0.6
  EXPECT_EQ(team.decisions[1].role_of_player[1], Role::kGoalKeeper);
  for (auto& r : team.robots) EXPECT_EQ(r.epoch().authority, 1);
}

TEST(ClaimsRobot, APenalisedLeadersClaimPassesOn) {
  Team team;
  for (int k = 0; k < 30; ++k) team.cycle();
  team.penalise(3, true);
  team.perception[3].pose = {0.0, -3.2, 0.0};
  for (int k = 0; k < 20; ++k) team.cycle();
  EXPECT_EQ(team.leaders(), 1);
  EXPECT_NE(team.decisions[1].role_of_player[3], Role::kLeader);
  EXPECT_TRUE(team.all_agree({1, 2, 4, 5}));
}

TEST(ClaimsRobot, APenalisedKeeperIsReplacedAsTheGameControllerSays) {
  Team team;
  for (int k = 0; k < 30; ++k) team.cycle();
  team.penalise(1, true);
  team.gc.teams[0].goalkeeper = 2;
  for (int k = 0; k < 30; ++k) team.cycle();
  EXPECT_EQ(team.decisions[2].role_of_player[2], Role::kGoalKeeper);
  EXPECT_EQ(team.leaders(), 1);
  EXPECT_TRUE(team.all_agree({2, 3, 4, 5}));
  // Player 2 is the lowest in play: the new authority continued the epoch.
  EXPECT_EQ(team.robots[3].epoch().authority, 2);
  EXPECT_GT(team.robots[3].epoch().epoch, 1);
}

TEST(ClaimsRobot, AClaimMissedByOneRobotReachesItThroughAnother) {
  Team team;
  for (int k = 0; k < 30; ++k) team.cycle();
  team.deaf[5] = true;
  team.perception[4].pose = {0.5, 0.0, 0.0};  // player 4 now right at the ball
  team.perception[3].pose = {-2.5, 2.5, 0.0};
  for (int k = 0; k < 25; ++k) team.cycle();  // the handover is scheduled 1 s after the claim
  EXPECT_EQ(team.decisions[4].role_of_player[4], Role::kLeader);
  EXPECT_NE(team.robots[4].claim().holder, 4);  // player 5 missed it
  team.deaf[5] = false;
  for (int k = 0; k < 150 && team.robots[4].claim().holder != 4; ++k) team.cycle();
  EXPECT_EQ(team.robots[4].claim().holder, 4);
  team.cycle();
  EXPECT_EQ(team.leaders(), 1);
}

TEST(ClaimsRobot, ATakenClaimTakesEffectWhenItsMessageIsHeardBack) {
  ClaimsRobotConfig c;
  c.player = 3;
  ClaimsRobot robot(c);
  Team team;  // for its GameController packet and perception
  robot.on_game_controller(team.gc, 0.0);
  team::Assignment a = robot.decide(team.perception[3], 0.0);
  EXPECT_NE(a.role_of_player[3], Role::kLeader);  // proposed, not yet heard back
  const auto m = robot.poll_send(0.0);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->leader.holder, 3);
  EXPECT_EQ(robot.claim().holder, 0);
  robot.on_message(*m, 0.1);
  EXPECT_EQ(robot.claim().holder, 3);
  a = robot.decide(team.perception[3], 0.1);
  EXPECT_EQ(a.role_of_player[3], Role::kLeader);
}

TEST(ClaimsRobot, NeverSendsBeyondItsShareOfTheBudget) {
  Team team;
  team.gc.teams[0].message_budget = 10;  // a share of 2 per robot until the next packet
  team.cycle();
  team.gc_silent = true;
  for (int k = 0; k < 100; ++k) team.cycle();
  EXPECT_LE(team.sent, 10);  // no robot beyond its share of 2
  EXPECT_GE(team.sent, 5);
  team.gc_silent = false;
  team.gc.teams[0].message_budget = 0;
  const int before = team.sent;
  for (int k = 0; k < 50; ++k) team.cycle();
  EXPECT_EQ(team.sent, before);
}

}  // namespace
}  // namespace naoloop::claims
