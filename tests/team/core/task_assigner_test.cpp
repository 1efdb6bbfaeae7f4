// The TaskAssigner: the report's roles (Table 2.1), its Leader2 and Palang scenarios, hysteresis,
// robots out of play, and agreement of robots that heard the same.
#include "team/core/task_assigner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "team_test_helpers.h"

namespace naoloop::team {
namespace {

using testing::playing;
using testing::ready;
using testing::robot_at;
using testing::seeing_ball;

// Five robots spread over our half, all seeing the ball at (bx, by).
std::vector<TeammateState> spread_team(double bx, double by) {
  return {seeing_ball(robot_at(1, -4.2, 0.0), bx, by), seeing_ball(robot_at(2, -1.0, 1.0), bx, by),
          seeing_ball(robot_at(3, -2.0, -1.5), bx, by), seeing_ball(robot_at(4, -3.0, 0.5), bx, by),
          seeing_ball(robot_at(5, 0.5, -0.5, 2.36), bx, by)};  // 5 faces the centre
}

int holder_of(const Assignment& a, Role role) {
  int holder = 0;
  for (int p = 1; p <= kMaxPlayers; ++p) {
    if (a.role_of_player[p] == role) {
      EXPECT_EQ(holder, 0) << role_name(role) << " held twice";
      holder = p;
    }
  }
  return holder;
}

int count_of(const Assignment& a, Role role) {
  int n = 0;
  for (int p = 1; p <= kMaxPlayers; ++p) n += a.role_of_player[p] == role ? 1 : 0;
  return n;
}

class BothMethods : public ::testing::TestWithParam<AssignmentMethod> {};

TEST_P(BothMethods, PlayerOneIsAlwaysTheGoalKeeperEvenNextToTheBall) {
  TaskAssigner assigner(default_formation(), GetParam(), 2);
  std::vector<TeammateState> team = spread_team(-3.9, 0.2);
  const Assignment a = assigner.decide(team, playing(), 0.0);
  EXPECT_EQ(a.role_of_player[1], Role::kGoalKeeper);
  EXPECT_EQ(count_of(a, Role::kGoalKeeper), 1);
  EXPECT_NE(holder_of(a, Role::kLeader), 1);
  EXPECT_NE(holder_of(a, Role::kLeader), 0);
}

TEST_P(BothMethods, APenalisedKeeperHasNoRoleAndNoOneElseKeepsGoal) {
  TaskAssigner assigner(default_formation(), GetParam(), 3);
  std::vector<TeammateState> team = spread_team(1.0, 0.0);
  team[0].penalised = true;
  const Assignment a = assigner.decide(team, playing(), 0.0);
  EXPECT_EQ(a.role_of_player[1], Role::kNone);
  EXPECT_EQ(count_of(a, Role::kGoalKeeper), 0);
  for (int p = 2; p <= 5; ++p) EXPECT_NE(a.role_of_player[p], Role::kNone) << "player " << p;
}

TEST_P(BothMethods, AKeeperNotHeardFromHasNoRoleAndNoOneElseKeepsGoal) {
  TaskAssigner assigner(default_formation(), GetParam(), 3);
  std::vector<TeammateState> team = spread_team(1.0, 0.0);
  team[0].heard_age_s = default_formation().teammate_timeout_s + 1.0;
  const Assignment a = assigner.decide(team, playing(), 0.0);
  EXPECT_EQ(a.role_of_player[1], Role::kNone);
  EXPECT_EQ(count_of(a, Role::kGoalKeeper), 0);
}

TEST_P(BothMethods, TheLeaderIsTheLowestTimeToTheBallNotTheNearest) {
  TaskAssigner assigner(default_formation(), GetParam(), 1);
  // Robot 2 is 1 m from the ball but faces away (a half turn at 0.25 rad/s is 12.6 s); robot 3 is
  // 2 m away facing it (about 10 s).
  std::vector<TeammateState> team = {
      seeing_ball(robot_at(1, -4.2, 0), 0, 0), seeing_ball(robot_at(2, -1.0, 0.0, M_PI), 0, 0),
      seeing_ball(robot_at(3, 0.0, -2.0, M_PI / 2), 0, 0), seeing_ball(robot_at(4, -3.0, 2.0), 0, 0),
      seeing_ball(robot_at(5, -3.5, -2.0), 0, 0)};
  EXPECT_EQ(holder_of(assigner.decide(team, playing(), 0.0), Role::kLeader), 3);
}

TEST_P(BothMethods, AFallenRobotNextToTheBallIsNotTheLeader) {
  TaskAssigner assigner(default_formation(), GetParam(), 1);
  std::vector<TeammateState> team = spread_team(0.6, -0.6);  // robot 5 stands next to it
  EXPECT_EQ(holder_of(assigner.decide(team, playing(), 0.0), Role::kLeader), 5);
  assigner.reset();
  team[4].fallen = true;
  const Assignment a = assigner.decide(team, playing(), 0.0);
  EXPECT_NE(holder_of(a, Role::kLeader), 5);
  EXPECT_NE(a.role_of_player[5], Role::kNone);  // still in play, on another task
}

TEST_P(BothMethods, PenalisedAndSilentFieldPlayersAreOutAndTheFirstTasksAreKept) {
  TaskAssigner assigner(default_formation(), GetParam(), 2);
  std::vector<TeammateState> team = spread_team(0.0, 0.0);
  team[2].penalised = true;                                            // player 3
  team[3].heard_age_s = default_formation().teammate_timeout_s + 0.5;  // player 4
  const Assignment a = assigner.decide(team, playing(), 0.0);
  EXPECT_EQ(a.role_of_player[3], Role::kNone);
  EXPECT_EQ(a.role_of_player[4], Role::kNone);
  // Two field players: the playing list's first two tasks, Leader and Defender.
  EXPECT_EQ(count_of(a, Role::kLeader), 1);
  EXPECT_EQ(count_of(a, Role::kDefender), 1);
  EXPECT_EQ(count_of(a, Role::kSupporter) + count_of(a, Role::kForward), 0);
}

TEST_P(BothMethods, ANegativeAgeIsJustHeardAndANaNAgeNeverHeard) {
  TaskAssigner assigner(default_formation(), GetParam(), 2);
  std::vector<TeammateState> team = spread_team(0.0, 0.0);
  team[2].heard_age_s = -0.004;  // clocks a few milliseconds apart
  team[3].heard_age_s = std::nan("");
  const Assignment a = assigner.decide(team, playing(), 0.0);
  EXPECT_NE(a.role_of_player[3], Role::kNone);
  EXPECT_EQ(a.role_of_player[4], Role::kNone);
}

TEST_P(BothMethods, EveryFieldPlayerGetsOneTaskOfTheList) {
  TaskAssigner assigner(default_formation(), GetParam(), 4);
  const Assignment a = assigner.decide(spread_team(0.5, 1.0), playing(), 0.0);
  EXPECT_EQ(count_of(a, Role::kLeader), 1);
  EXPECT_EQ(count_of(a, Role::kDefender), 1);
  EXPECT_EQ(count_of(a, Role::kSupporter), 1);
  EXPECT_EQ(count_of(a, Role::kForward), 1);
  for (int p = 2; p <= 5; ++p) EXPECT_GE(a.task_of_player[p], 0);
}

// The report's Leader2: the Leader is beyond the ball (on the opponent's side of it) deep in our
// half, so the second closest robot, in front of the ball, becomes Leader2 until the Leader is in
// front of the ball again.
TEST_P(BothMethods, Leader2HelpsWhileTheLeaderIsBeyondTheBallDeepInOurHalf) {
  TaskAssigner assigner(default_formation(), GetParam(), 1);
  const double bx = -2.5, by = 0.0;
  std::vector<TeammateState> team = {
      seeing_ball(robot_at(1, -4.2, 0), bx, by), seeing_ball(robot_at(2, -2.2, 0.1, M_PI), bx, by),
      seeing_ball(robot_at(3, -3.2, 0.2, 0.0), bx, by), seeing_ball(robot_at(4, 0.0, 1.5), bx, by),
      seeing_ball(robot_at(5, 1.0, -1.0), bx, by)};
  Assignment a = assigner.decide(team, playing(), 0.0);
  EXPECT_EQ(holder_of(a, Role::kLeader), 2);
  EXPECT_EQ(holder_of(a, Role::kLeader2), 3);
  EXPECT_TRUE(assigner.leader2_active());

  // The Leader walks round the ball: in front of it (towards our goal), Leader2 ends.
  team[1].pose = {-2.8, 0.0, 0.0};
  a = assigner.decide(team, playing(), 5.0);
  EXPECT_EQ(count_of(a, Role::kLeader2), 0);
  EXPECT_FALSE(assigner.leader2_active());
}

TEST_P(BothMethods, NoLeader2WhenTheBallIsNotDeepInOurHalf) {
  TaskAssigner assigner(default_formation(), GetParam(), 1);
  const double bx = 0.5, by = 0.0;
  std::vector<TeammateState> team = {
      seeing_ball(robot_at(1, -4.2, 0), bx, by), seeing_ball(robot_at(2, 0.8, 0.1, M_PI), bx, by),
      seeing_ball(robot_at(3, -0.2, 0.2, 0.0), bx, by), seeing_ball(robot_at(4, -2.0, 1.5), bx, by),
      seeing_ball(robot_at(5, -3.0, -1.0), bx, by)};
  EXPECT_EQ(count_of(assigner.decide(team, playing(), 0.0), Role::kLeader2), 0);
}

// The report's Palang: near the side line in READY on our kick-off, in the opponent half when the
// game starts, for palang_duration_s; never on their kick-off.
TEST_P(BothMethods, PalangGoesToTheSideLineInReadyAndToTheOpponentHalfAfterOurKickoff) {
  const Formation f = default_formation();
  TaskAssigner assigner(f, GetParam(), 1);
  std::vector<TeammateState> team = {robot_at(1, -0.6, -3.0), robot_at(2, -1.3, -3.0),
                                     robot_at(3, -2.0, -3.0), robot_at(4, -2.7, -3.0),
                                     robot_at(5, -3.4, -3.0)};
  Assignment a = assigner.decide(team, ready(true), 0.0);
  const int palang = holder_of(a, Role::kPalang);
  ASSERT_NE(palang, 0);
  EXPECT_GT(std::abs(a.target_of_player[palang].y_m), f.field.half_width_m() - 0.5);
  EXPECT_LT(a.target_of_player[palang].x_m, 0.0);
  const int leader = holder_of(a, Role::kLeader);
  ASSERT_NE(leader, 0);
  EXPECT_NEAR(a.target_of_player[leader].x_m, f.leader.kickoff_our_x_m, 1e-9);

  a = assigner.decide(team, playing(3.0, true), 30.0);
  const int palang_playing = holder_of(a, Role::kPalang);
  ASSERT_NE(palang_playing, 0);
  EXPECT_GT(a.target_of_player[palang_playing].x_m, 0.0);

  a = assigner.decide(team, playing(f.palang_duration_s + 1.0, true), 60.0);
  EXPECT_EQ(count_of(a, Role::kPalang), 0);
}

TEST_P(BothMethods, NoPalangOnTheirKickoff) {
  TaskAssigner assigner(default_formation(), GetParam(), 1);
  const std::vector<TeammateState> team = spread_team(0.0, 0.0);
  EXPECT_EQ(count_of(assigner.decide(team, ready(false), 0.0), Role::kPalang), 0);
  EXPECT_EQ(count_of(assigner.decide(team, playing(3.0, false), 10.0), Role::kPalang), 0);
}

// Two robots at nearly the same time to the ball, the difference changing sign every cycle (noisy
// localisation): the Leader must not flicker.
int leader_changes(const Formation& formation, AssignmentMethod method) {
  TaskAssigner assigner(formation, method, 1);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.03);
  int changes = 0, previous = 0;
  for (int cycle = 0; cycle < 200; ++cycle) {
    const double wobble = (cycle % 2 == 0 ? 0.08 : -0.08) + noise(rng);  // about +-0.75 s
    std::vector<TeammateState> team = {
        seeing_ball(robot_at(1, -4.2, 0), 0, 0), seeing_ball(robot_at(2, -2.0 + wobble, 0.5), 0, 0),
        seeing_ball(robot_at(3, -2.0 - wobble, -0.5), 0, 0), seeing_ball(robot_at(4, -3.0, 2.0), 0, 0),
        seeing_ball(robot_at(5, -3.0, -2.0), 0, 0)};
    const int leader = holder_of(assigner.decide(team, playing(), 0.1 * cycle), Role::kLeader);
    if (previous != 0 && leader != previous) ++changes;
    previous = leader;
  }
  return changes;
}

TEST_P(BothMethods, HysteresisKeepsTheLeaderWhenCostsAreNearlyEqual) {
  EXPECT_EQ(leader_changes(default_formation(), GetParam()), 0);
  Formation no_hysteresis = default_formation();
  no_hysteresis.hysteresis = {0.0, 0.0, 0.0, 0.0, false};
  EXPECT_GT(leader_changes(no_hysteresis, GetParam()), 20);  // what the hysteresis prevents
}

TEST_P(BothMethods, AChangedAssignmentIsHeldForTheMinimumTime) {
  Formation f = default_formation();
  f.hysteresis.leader_bonus_s = 0.0;
  f.hysteresis.task_bonus_s = 0.0;
  TaskAssigner assigner(f, GetParam(), 1);
  std::vector<TeammateState> team = spread_team(0.0, 0.0);  // robot 5 is next to the ball
  EXPECT_EQ(holder_of(assigner.decide(team, playing(), 10.0), Role::kLeader), 5);
  team[1].pose = {-0.1, 0.0, 0.0};  // robot 2 is now the closest by far
  EXPECT_EQ(holder_of(assigner.decide(team, playing(), 10.5), Role::kLeader), 5);
  EXPECT_EQ(holder_of(assigner.decide(team, playing(), 10.0 + f.hysteresis.min_hold_s + 0.1), Role::kLeader),
            2);
}

TEST_P(BothMethods, ALostRobotIsAForcedChangeNotHeld) {
  TaskAssigner assigner(default_formation(), GetParam(), 1);
  std::vector<TeammateState> team = spread_team(0.0, 0.0);
  EXPECT_EQ(holder_of(assigner.decide(team, playing(), 10.0), Role::kLeader), 5);
  team[4].penalised = true;
  const Assignment a = assigner.decide(team, playing(), 10.1);
  EXPECT_EQ(a.role_of_player[5], Role::kNone);
  EXPECT_NE(holder_of(a, Role::kLeader), 0);
}

// Every robot runs its own assigner; with the same heard states they agree, cycle after cycle.
TEST_P(BothMethods, RobotsWithTheSameInformationAgree) {
  std::vector<TaskAssigner> robots;
  for (int p = 1; p <= kMaxPlayers; ++p) robots.emplace_back(default_formation(), GetParam(), p);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> x(-4.3, 4.3), y(-2.9, 2.9), theta(-M_PI, M_PI);
  std::vector<TeammateState> team = spread_team(0, 0);
  for (int cycle = 0; cycle < 300; ++cycle) {
    if (cycle % 5 == 0) {  // a message changes the picture
      TeammateState& s = team[static_cast<std::size_t>(cycle / 5 % 5)];
      s.pose = {x(rng), y(rng), theta(rng)};
      s = seeing_ball(s, x(rng), y(rng));
      s.fallen = cycle % 35 == 0;
    }
    const GameInfo game = cycle < 100 ? ready(cycle < 50) : playing(0.1 * (cycle - 100), true);
    std::uint32_t first = 0;
    for (int p = 1; p <= kMaxPlayers; ++p) {
      const std::uint32_t h = robots[static_cast<std::size_t>(p - 1)].decide(team, game, 0.1 * cycle).hash();
      if (p == 1) first = h;
      EXPECT_EQ(h, first) << "cycle " << cycle << ", player " << p;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Team, BothMethods,
                         ::testing::Values(AssignmentMethod::kPostsRoles, AssignmentMethod::kAuction),
                         [](const auto& info) { return std::string(method_name(info.param)); });

TEST(TaskAssigner, MinMaxPlacesKeepTheLongestWalkShortest) {
  // Posts+roles matches the Supporter's place and the posts by min-max; the auction hands them out
  // greedily in list order, so with the same Leader its longest walk is never shorter.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(-4.0, 4.0), y(-2.8, 2.8);
  const Formation f = default_formation();
  int shorter = 0, compared = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const double bx = x(rng), by = y(rng);
    std::vector<TeammateState> team = {seeing_ball(robot_at(1, -4.2, 0), bx, by)};
    for (int p = 2; p <= 5; ++p) team.push_back(seeing_ball(robot_at(p, x(rng), y(rng)), bx, by));
    auto longest_walk = [&](const Assignment& a) {
      double worst = 0.0;
      for (int p = 2; p <= 5; ++p) {
        if (a.role_of_player[p] == Role::kLeader || a.role_of_player[p] == Role::kLeader2) continue;
        const auto& t = a.target_of_player[p];
        worst = std::max(worst, travel_time_s(team[static_cast<std::size_t>(p - 1)], t.x_m, t.y_m, f.travel));
      }
      return worst;
    };
    TaskAssigner posts(f, AssignmentMethod::kPostsRoles, 1), auction(f, AssignmentMethod::kAuction, 1);
    const Assignment a = posts.decide(team, playing(), 0.0);
    const Assignment b = auction.decide(team, playing(), 0.0);
    if (holder_of(a, Role::kLeader) != holder_of(b, Role::kLeader) || posts.leader2_active()) continue;
    ++compared;
    EXPECT_LE(longest_walk(a), longest_walk(b) + 1e-9) << "trial " << trial;
    shorter += longest_walk(a) < longest_walk(b) - 1e-9 ? 1 : 0;
  }
  EXPECT_GT(compared, 150);
  EXPECT_GT(shorter, 0);
}

TEST(TaskAssigner, RejectsAPlayerOutsideOneToFive) {
  EXPECT_THROW(TaskAssigner(default_formation(), AssignmentMethod::kPostsRoles, 0), std::invalid_argument);
  EXPECT_THROW(TaskAssigner(default_formation(), AssignmentMethod::kPostsRoles, 6), std::invalid_argument);
}

}  // namespace
}  // namespace naoloop::team
