// The walking opponents in the match world: they walk towards the ball and stop short of it, push the
// ball and our robots through their contacts, walk the same way from the same config, and refuse bad
// parameters by name.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "match_world_test_support.h"
#include "motion/match_world/match_world.h"
#include "platform/util/input_error.h"

namespace naoloop::match_world {
namespace {

using testing::cycles_for;
using testing::test_config;

// Our one robot out of the way at (-3, 2); one walker at (x, 0) facing -x; the ball at the centre.
MatchWorldConfig one_walker(double x_m) {
  MatchWorldConfig config = test_config(1);
  config.robots = {{-3.0, 2.0, 0.0}};
  config.opponents = Opponents::kWalking;
  config.opponent_poses = {{x_m, 0.0, M_PI}};
  return config;
}

double distance_to_ball_m(const WorldTruth& truth, std::size_t opponent) {
  const FieldPose& p = truth.opponents.at(opponent);
  return std::hypot(p.x_m - truth.ball.position_m.x(), p.y_m - truth.ball.position_m.y());
}

TEST(WalkingWorld, AWalkerWalksToTheBallAndStopsShortOfItWithoutTouchingIt) {
  const MatchWorldConfig config = one_walker(1.5);
  MatchWorld world(config);
  ASSERT_EQ(world.truth().opponents.size(), 1u);
  EXPECT_EQ(world.truth().opponents[0].x_m, 1.5);  // standing still while the world settled
  int ball_contacts = 0;
  for (int k = 0; k < cycles_for(config, 4.0); ++k) {
    world.step_cycle();
    ball_contacts += world.truth().ball_contacts_with_players;
  }
  EXPECT_NEAR(world.opponent_poses()[0].x_m, 1.5 - 4.0 * 0.15, 0.01);  // at 0.15 m/s
  for (int k = 0; k < cycles_for(config, 8.0); ++k) {
    world.step_cycle();
    ball_contacts += world.truth().ball_contacts_with_players;
  }
  const WorldTruth truth = world.truth();
  EXPECT_NEAR(distance_to_ball_m(truth, 0), config.walkers.stop_short_m, 0.005);
  EXPECT_EQ(truth.opponents[0].x_m, world.opponent_poses()[0].x_m);
  EXPECT_EQ(ball_contacts, 0);
  EXPECT_LT(truth.ball.position_m.head<2>().norm(), 1e-3);  // the ball where it was
}

TEST(WalkingWorld, AWalkerThatDoesNotStopShortPushesTheBallAheadOfIt) {
  MatchWorldConfig config = one_walker(1.0);
  config.walkers.stop_short_m = 0.0;
  MatchWorld world(config);
  int ball_contacts = 0;
  for (int k = 0; k < cycles_for(config, 10.0); ++k) {
    world.step_cycle();
    ball_contacts += world.truth().ball_contacts_with_players;
  }
  const WorldTruth truth = world.truth();
  EXPECT_GT(ball_contacts, 0);
  // 1.5 m walked in 10 s: the ball pushed about 0.6 m along -x, ahead of the walker's front face.
  EXPECT_LT(truth.ball.position_m.x(), -0.3);
  EXPECT_LT(truth.ball.position_m.x(), truth.opponents[0].x_m);
  EXPECT_NEAR(truth.ball.position_m.z(), 0.05, 0.005);  // on the floor
}

TEST(WalkingWorld, AWalkerPushesOurRobotStandingInItsWay) {
  MatchWorldConfig config = one_walker(1.5);
  config.robots = {{0.7, 0.0, 0.0}};  // between the walker and the ball, its back to the walker
  MatchWorld world(config);
  const Eigen::Vector3d start = world.truth().robots[0].torso_in_world.translation();
  int player_contacts = 0;
  for (int k = 0; k < cycles_for(config, 8.0); ++k) {
    world.step_cycle();
    player_contacts += world.truth().player_contacts;
  }
  const WorldTruth truth = world.truth();
  EXPECT_GT(player_contacts, 0);
  const Eigen::Vector3d moved = truth.robots[0].torso_in_world.translation() - start;
  EXPECT_LT(moved.x(), -0.1) << "the robot was not pushed towards -x";
  EXPECT_LT(truth.opponents[0].x_m, 1.5 - 0.5);  // the walker went on
}

std::vector<std::vector<FieldPose>> opponent_trajectories(const MatchWorldConfig& config, int cycles) {
  MatchWorld world(config);
  world.roll_ball(0.0, 0.0, Eigen::Vector2d(0.3, 0.2));
  std::vector<std::vector<FieldPose>> out;
  for (int k = 0; k < cycles; ++k) {
    world.step_cycle();
    out.push_back(world.opponent_poses());
  }
  return out;
}

TEST(WalkingWorld, TheSameConfigGivesTheSameOpponentTrajectoriesBitForBit) {
  MatchWorldConfig config = test_config(2);
  config.opponents = Opponents::kWalking;  // mirrored: (4.2, 0) and (3, -1), facing -x
  const int cycles = cycles_for(config, 3.0);
  const auto first = opponent_trajectories(config, cycles);
  const auto second = opponent_trajectories(config, cycles);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t c = 0; c < first.size(); ++c) {
    ASSERT_EQ(first[c].size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
      ASSERT_EQ(first[c][k].x_m, second[c][k].x_m) << "cycle " << c << " opponent " << k;
      ASSERT_EQ(first[c][k].y_m, second[c][k].y_m) << "cycle " << c << " opponent " << k;
      ASSERT_EQ(first[c][k].heading_rad, second[c][k].heading_rad) << "cycle " << c << " opponent " << k;
    }
  }
  for (std::size_t k = 0; k < 2; ++k) {  // and they did walk
    const std::vector<FieldPose> start = opponent_poses_of(config);
    EXPECT_GT(std::hypot(first.back()[k].x_m - start[k].x_m, first.back()[k].y_m - start[k].y_m), 0.3);
  }
}

TEST(WalkingWorld, StaticOpponentsStayWhereTheyStand) {
  MatchWorldConfig config = one_walker(1.5);
  config.opponents = Opponents::kStatic;
  MatchWorld world(config);
  for (int k = 0; k < cycles_for(config, 1.0); ++k) world.step_cycle();
  ASSERT_EQ(world.truth().opponents.size(), 1u);
  EXPECT_EQ(world.truth().opponents[0].x_m, 1.5);
  EXPECT_EQ(world.truth().opponents[0].heading_rad, M_PI);
}

void expect_refused(const MatchWorldConfig& config, const std::string& field) {
  try {
    MatchWorld world(config);
    ADD_FAILURE() << field << " was accepted";
  } catch (const util::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(WalkingWorld, BadWalkerParametersAreInputErrorsNamingTheField) {
  MatchWorldConfig config = one_walker(1.5);
  config.walkers.speed_m_s = 0.0;
  expect_refused(config, "walkers.speed_m_s");
  config.walkers.speed_m_s = 2.0;
  expect_refused(config, "walkers.speed_m_s");
  config = one_walker(1.5);
  config.walkers.turn_rad_s = std::nan("");
  expect_refused(config, "walkers.turn_rad_s");
  config = one_walker(1.5);
  config.walkers.stop_short_m = -0.1;
  expect_refused(config, "walkers.stop_short_m");
  EXPECT_EQ(opponents_from_name("walking", "--opponents"), Opponents::kWalking);
  EXPECT_STREQ(opponents_name(Opponents::kStatic), "static");
  EXPECT_THROW(opponents_from_name("running", "--opponents"), util::InputError);
}

}  // namespace
}  // namespace naoloop::match_world
