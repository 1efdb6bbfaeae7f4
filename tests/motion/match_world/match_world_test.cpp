// The match world: robots standing, bodies that touch without overlapping, the ball rolling and
// stopping, the same world from the same seed.
#include "motion/match_world/match_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "match_world_test_support.h"
#include "platform/robot/nao_joints.h"
#include "platform/util/input_error.h"

namespace naoloop::match_world {
namespace {

using testing::cycles_for;
using testing::heading_rad;
using testing::test_config;

TEST(MatchWorld, ThreeRobotsStandStillForTwoSecondsAtTheirPoses) {
  const MatchWorldConfig config = test_config(3);
  MatchWorld world(config);
  ASSERT_EQ(world.robot_count(), 3);
  const WorldTruth start = world.truth();
  for (int k = 0; k < cycles_for(config, 2.0); ++k) {
    world.step_cycle();
    const WorldTruth truth = world.truth();
    for (int r = 0; r < 3; ++r)
      ASSERT_FALSE(truth.robots[r].fallen) << "robot " << r << " fell at cycle " << k;
  }
  const WorldTruth end = world.truth();
  EXPECT_NEAR(end.time_s, 2.0, config.physics.cycle_s);
  for (int r = 0; r < 3; ++r) {
    const physics::GroundTruth& truth = end.robots[r];
    const Eigen::Vector3d moved =
        truth.torso_in_world.translation() - start.robots[r].torso_in_world.translation();
    EXPECT_LT(moved.norm(), 0.005) << "robot " << r;
    EXPECT_NEAR(truth.torso_in_world.translation().x(), config.robots[r].x_m, 0.05) << "robot " << r;
    EXPECT_NEAR(truth.torso_in_world.translation().y(), config.robots[r].y_m, 0.05) << "robot " << r;
    EXPECT_NEAR(heading_rad(truth), config.robots[r].heading_rad, 0.02) << "robot " << r;
    EXPECT_LT(std::abs(truth.left_sole_height_m), 0.002) << "robot " << r;
    EXPECT_LT(std::abs(truth.right_sole_height_m), 0.002) << "robot " << r;
    // Its own sensors: upright, its weight on its feet.
    const physics::SensorFrame& frame = world.sensors(r);
    double fsr_kg = 0.0;
    for (double kg : frame.fsr_kg) fsr_kg += kg;
    EXPECT_NEAR(fsr_kg, 5.3, 0.3) << "robot " << r;
    EXPECT_NEAR(frame.accel_m_s2[2], physics::kGravityM_S2, 0.3) << "robot " << r;
  }
  EXPECT_EQ(end.player_contacts, 0);
}

TEST(MatchWorld, ARobotFallingOntoAnotherTouchesItWithoutOverlapping) {
  MatchWorldConfig config = test_config(2);
  config.robots = {{0.0, 0.0, 0.0}, {0.42, 0.0, M_PI}};  // face to face
  config.ball_x_m = -2.0;
  MatchWorld world(config);
  world.push(0, "torso", Eigen::Vector3d(40.0, 0.0, 0.0), 0.3);
  int cycles_in_contact = 0;
  double deepest_m = 0.0, deepest_at_rest_m = 0.0;
  double closest_torsos_m = 1.0;
  for (int k = 0; k < cycles_for(config, 3.0); ++k) {
    world.step_cycle();
    const WorldTruth truth = world.truth();
    if (truth.player_contacts > 0) ++cycles_in_contact;
    deepest_m = std::max(deepest_m, truth.deepest_player_overlap_m);
    if (truth.time_s > 2.0) deepest_at_rest_m = std::max(deepest_at_rest_m, truth.deepest_player_overlap_m);
    const Eigen::Vector3d between =
        truth.robots[1].torso_in_world.translation() - truth.robots[0].torso_in_world.translation();
    closest_torsos_m = std::min(closest_torsos_m, between.norm());
  }
  EXPECT_TRUE(world.truth().robots[0].fallen);
  EXPECT_GT(cycles_in_contact, 0) << "the pushed robot never reached the other";
  // MuJoCo's contacts are soft: the impact at 2 m/s presses the shapes 15 mm into each other for a
  // few cycles; lying on each other, they overlap by less than a millimetre.
  EXPECT_LT(deepest_m, 0.02);
  EXPECT_LT(deepest_at_rest_m, 0.001);
  EXPECT_GT(closest_torsos_m, 0.12);  // the torso boxes are 0.10 m deep
}

TEST(MatchWorld, AFallenRobotCarriedToTheTouchlineStandsThereAndTheOthersStayPut) {
  MatchWorldConfig config = test_config(2);
  config.robots = {{0.0, 1.0, 0.0}, {1.0, -1.0, 0.0}};
  MatchWorld world(config);
  world.push(0, "torso", Eigen::Vector3d(40.0, 0.0, 0.0), 0.3);
  for (int k = 0; k < cycles_for(config, 3.0); ++k) world.step_cycle();
  ASSERT_TRUE(world.truth().robots[0].fallen);
  const Eigen::Vector3d other = world.truth().robots[1].torso_in_world.translation();
  world.carry_robot(0, {-3.2, 3.0, -M_PI / 2});
  for (int k = 0; k < cycles_for(config, 2.0); ++k) {
    world.step_cycle();
    ASSERT_FALSE(world.truth().robots[0].fallen) << "fell again at cycle " << k;
  }
  const physics::GroundTruth carried = world.truth().robots[0];
  EXPECT_NEAR(carried.torso_in_world.translation().x(), -3.2, 0.05);
  EXPECT_NEAR(carried.torso_in_world.translation().y(), 3.0, 0.05);
  EXPECT_NEAR(heading_rad(carried), -M_PI / 2, 0.03);
  EXPECT_LT(std::abs(carried.left_sole_height_m), 0.003);
  EXPECT_LT(std::abs(carried.right_sole_height_m), 0.003);
  EXPECT_LT((world.truth().robots[1].torso_in_world.translation() - other).norm(), 0.005);
}

TEST(MatchWorld, ARolledBallTravelsAFewMetresAndStops) {
  MatchWorldConfig config = test_config(1);
  MatchWorld world(config);
  world.roll_ball(-1.0, 0.5, Eigen::Vector2d(2.0, 0.0));
  double peak_height_m = 0.0;
  for (int k = 0; k < cycles_for(config, 6.0); ++k) {
    world.step_cycle();
    peak_height_m = std::max(peak_height_m, world.truth().ball.position_m.z());
  }
  const BallTruth ball = world.truth().ball;
  const double travelled_m = std::hypot(ball.position_m.x() + 1.0, ball.position_m.y() - 0.5);
  EXPECT_GT(travelled_m, 1.5);
  EXPECT_LT(travelled_m, 4.0);
  EXPECT_LT(std::abs(ball.position_m.y() - 0.5), 0.05);  // straight on
  EXPECT_LT(ball.velocity_m_s.norm(), 0.01);             // at rest
  EXPECT_NEAR(ball.position_m.z(), 0.05, 0.002);         // on the floor
  EXPECT_LT(peak_height_m, 0.055);                       // rolled, never bounced
}

TEST(MatchWorld, ABallRolledAtARobotsFeetIsStoppedByThem) {
  MatchWorldConfig config = test_config(1);
  config.robots = {{0.0, 0.0, 0.0}};
  config.ball_x_m = 2.0;
  MatchWorld world(config);
  world.roll_ball(0.6, 0.05, Eigen::Vector2d(-1.5, 0.0));  // at the left foot
  int contacts = 0;
  double nearest_x_m = 1.0;
  for (int k = 0; k < cycles_for(config, 2.0); ++k) {
    world.step_cycle();
    const WorldTruth truth = world.truth();
    contacts += truth.ball_contacts_with_players;
    nearest_x_m = std::min(nearest_x_m, truth.ball.position_m.x());
  }
  const BallTruth ball = world.truth().ball;
  EXPECT_GT(contacts, 0);
  // It stops against the toes (the foot's contact box is 12 mm tall: the ball rides onto its edge
  // and rests there) and never gets between the feet.
  EXPECT_GT(nearest_x_m, 0.06);
  EXPECT_LT(ball.position_m.x(), 0.2);
  EXPECT_LT(ball.velocity_m_s.norm(), 0.01);
}

TEST(MatchWorld, ARobotFallingOntoTheBallMovesIt) {
  MatchWorldConfig config = test_config(1);
  config.robots = {{0.0, 0.0, 0.0}};
  config.ball_x_m = 0.3;  // lying ahead of the robot
  MatchWorld world(config);
  const Eigen::Vector3d before = world.truth().ball.position_m;
  world.push(0, "torso", Eigen::Vector3d(40.0, 0.0, 0.0), 0.3);
  int contacts = 0;
  for (int k = 0; k < cycles_for(config, 2.0); ++k) {
    world.step_cycle();
    contacts += world.truth().ball_contacts_with_players;
  }
  EXPECT_GT(contacts, 0);
  EXPECT_GT((world.truth().ball.position_m - before).head<2>().norm(), 0.05);
}

physics::JointCommandFrame nodding(std::uint64_t cycle) {
  physics::JointCommandFrame command;
  command.position_rad = robot::standing_pose_rad();
  command.stiffness.fill(1.0);
  command.position_rad[robot::index(robot::Joint::kHeadYaw)] =
      0.5 * std::sin(0.05 * static_cast<double>(cycle));
  return command;
}

WorldTruth run_nodding(const MatchWorldConfig& config, int cycles,
                       std::vector<physics::SensorFrame>& frames) {
  MatchWorld world(config);
  world.roll_ball(0.0, 0.0, Eigen::Vector2d(0.3, 0.2));
  for (int k = 0; k < cycles; ++k) {
    for (int r = 0; r < world.robot_count(); ++r) world.set_command(r, nodding(world.cycle() + r));
    world.step_cycle();
  }
  for (int r = 0; r < world.robot_count(); ++r) frames.push_back(world.sensors(r));
  return world.truth();
}

bool same_frames(const physics::SensorFrame& a, const physics::SensorFrame& b) {
  return a.position_rad == b.position_rad && a.gyro_rad_s == b.gyro_rad_s && a.accel_m_s2 == b.accel_m_s2 &&
         a.fsr_kg == b.fsr_kg && a.current_a == b.current_a;
}

TEST(MatchWorld, TheSameSeedAndCommandsGiveTheSameWorldBitForBit) {
  const MatchWorldConfig config = test_config(2);
  std::vector<physics::SensorFrame> first_frames, second_frames, other_frames;
  const WorldTruth first = run_nodding(config, 120, first_frames);
  const WorldTruth second = run_nodding(config, 120, second_frames);
  for (int r = 0; r < 2; ++r) {
    EXPECT_TRUE(first.robots[r].torso_in_world.matrix() == second.robots[r].torso_in_world.matrix());
    EXPECT_TRUE(same_frames(first_frames[r], second_frames[r])) << "robot " << r;
  }
  EXPECT_TRUE(first.ball.position_m == second.ball.position_m);
  EXPECT_TRUE(first.ball.velocity_m_s == second.ball.velocity_m_s);
  for (int r = 0; r < 2; ++r) {  // the truth's head follows the command
    const double head_rad = first.joint_positions_rad[r][robot::index(robot::Joint::kHeadYaw)];
    EXPECT_NEAR(head_rad, nodding(119 + r).position_rad[robot::index(robot::Joint::kHeadYaw)], 0.1);
  }
  // Each robot its own noise; another seed, other noise.
  EXPECT_FALSE(same_frames(first_frames[0], first_frames[1]));
  MatchWorldConfig other = config;
  other.physics.seed = 8;
  run_nodding(other, 120, other_frames);
  EXPECT_FALSE(same_frames(first_frames[0], other_frames[0]));
}

TEST(MatchWorld, StaticOpponentsStandMirroredAndStopTheBall) {
  MatchWorldConfig config = test_config(1);
  config.robots = {{-1.0, 0.0, 0.0}};
  config.opponents = Opponents::kStatic;  // one, at (1, 0)
  config.ball_x_m = 0.0;
  MatchWorld world(config);
  world.roll_ball(0.0, 0.0, Eigen::Vector2d(1.5, 0.0));
  int contacts = 0;
  double farthest_x_m = 0.0;
  for (int k = 0; k < cycles_for(config, 2.0); ++k) {
    world.step_cycle();
    contacts += world.truth().ball_contacts_with_players;
    farthest_x_m = std::max(farthest_x_m, world.truth().ball.position_m.x());
  }
  EXPECT_GT(contacts, 0);
  EXPECT_LT(farthest_x_m, 1.0 - 0.08);  // the obstacle's front face, 0.08 m before its centre
}

TEST(MatchWorld, ABadConfigIsAnInputErrorNamingTheField) {
  MatchWorldConfig config = test_config(2);
  config.robots.clear();
  EXPECT_THROW(MatchWorld{config}, util::InputError);
  config = test_config(2);
  config.robots[1] = {config.robots[0].x_m + 0.2, config.robots[0].y_m, 0.0};
  try {
    MatchWorld world(config);
    FAIL() << "two robots 0.2 m apart were accepted";
  } catch (const util::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("robots[1]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(kickoff_poses(6), util::InputError);
  config = test_config(1);
  config.robots[0].x_m = 6.0;
  EXPECT_THROW(MatchWorld{config}, util::InputError);
}

}  // namespace
}  // namespace naoloop::match_world
