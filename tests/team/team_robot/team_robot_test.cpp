// team_robot::TeamRobot, the robot's code the team service and the in-process simulation share:
// for each method, refused datagrams come back with their reason (a stale sequence too), nothing
// is sent before a GameController packet or outside READY / SET / PLAYING or while penalised,
// the first message goes out in READY, a spent budget holds changes back (counted), and a robot
// hears its own broadcast.
#include "team/team_robot/team_robot.h"

#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>
#include <string>

#include "team/claims/claims_message.h"
#include "team/spl/team_message.h"

namespace naoloop::team_robot {
namespace {

constexpr int kTeam = 9;

spl::GameControlData game(spl::GcState state, int budget = 1200) {
  spl::GameControlData d;
  d.state = state;
  d.kicking_team = kTeam;
  d.secs_remaining = 600;
  d.teams[0].team_number = kTeam;
  d.teams[0].goalkeeper = 1;
  d.teams[0].message_budget = static_cast<std::uint16_t>(budget);
  d.teams[1].team_number = kTeam + 1;
  return d;
}

team::TeammateState perception(double x_m) {
  team::TeammateState s;
  s.pose = {x_m, 0.5, 0.0};
  s.ball_seen = true;
  s.ball_x_m = 0.3;
  s.ball_age_s = 0.2;
  return s;
}

std::unique_ptr<TeamRobot> robot(team::AssignmentMethod method, int player = 2) {
  TeamRobotConfig c;
  c.method = method;
  c.player = player;
  c.team = kTeam;
  return make_team_robot(c);
}

// A ball a datagram tells: field frame, seen age_s before it was sent.
struct ToldBall {
  double x_m = 0.0, y_m = 0.0, age_s = 0.0;
};

// A valid datagram of `player` with `sequence` in the method's own message, telling `ball` if given.
std::vector<std::uint8_t> datagram(team::AssignmentMethod method, int player, std::uint16_t sequence,
                                   std::optional<ToldBall> ball = std::nullopt) {
  const auto fill = [&](auto& m) {
    m.team = kTeam;
    m.player = static_cast<std::uint8_t>(player);
    m.sequence = sequence;
    if (!ball) return;
    m.ball_seen = true;
    m.ball_x_m = ball->x_m;
    m.ball_y_m = ball->y_m;
    m.ball_age_s = ball->age_s;
  };
  if (method == team::AssignmentMethod::kClaims) {
    claims::ClaimsMessage m;
    fill(m);
    return claims::encode_claims_message(m);
  }
  spl::TeamMessage m;
  fill(m);
  return spl::encode_team_message(m);
}

class EveryMethod : public ::testing::TestWithParam<team::AssignmentMethod> {};

// The freshest teammate's ball, aged by the time since it was heard; never the robot's own.
TEST_P(EveryMethod, TellsTheFreshestBallATeammateToldNeverItsOwn) {
  auto r = robot(GetParam());  // player 2
  EXPECT_FALSE(r->teammates_ball(0.0).has_value());
  EXPECT_FALSE(r->on_datagram(datagram(GetParam(), 2, 1, ToldBall{0.0, 0.0, 0.0}), 1.0).has_value());
  EXPECT_FALSE(r->teammates_ball(1.0).has_value()) << "its own ball came back as a teammate's";
  EXPECT_FALSE(r->on_datagram(datagram(GetParam(), 3, 1, ToldBall{1.2, -0.4, 2.0}), 1.0).has_value());
  EXPECT_FALSE(r->on_datagram(datagram(GetParam(), 4, 1, ToldBall{-1.5, 0.6, 0.5}), 1.2).has_value());
  const auto ball = r->teammates_ball(1.5);
  ASSERT_TRUE(ball.has_value());
  EXPECT_EQ(ball->player, 4);
  EXPECT_NEAR(ball->x_m, -1.5, 0.001);
  EXPECT_NEAR(ball->y_m, 0.6, 0.001);
  EXPECT_NEAR(ball->age_s, 0.5 + 0.3, 0.051);  // the age travels in 0.1 s steps
}

TEST_P(EveryMethod, RefusesDatagramsWithTheirReasonAndCountsWhoWasHeard) {
  auto r = robot(GetParam());
  EXPECT_FALSE(r->on_datagram(datagram(GetParam(), 3, 10), 1.0).has_value());
  EXPECT_EQ(r->on_datagram(datagram(GetParam(), 3, 10), 1.1), spl::DropReason::kStale);
  EXPECT_EQ(r->on_datagram(datagram(GetParam(), 3, 9), 1.2), spl::DropReason::kStale);
  EXPECT_FALSE(r->on_datagram(datagram(GetParam(), 3, 11), 1.3).has_value());
  auto foreign = datagram(GetParam(), 4, 1);
  foreign[3] = kTeam + 1;  // the team byte of both layouts
  EXPECT_EQ(r->on_datagram(foreign, 1.4), spl::DropReason::kForeignTeam);
  const auto whole = datagram(GetParam(), 4, 1);
  const std::vector<std::uint8_t> shortened(whole.begin(), whole.begin() + 10);
  EXPECT_EQ(r->on_datagram(shortened, 1.5), spl::DropReason::kTruncated);
  EXPECT_FALSE(r->on_datagram(datagram(GetParam(), 5, 1), 2.0).has_value());
  EXPECT_EQ(r->heard_within(2.5, 1.0), 1);  // player 5 only
  EXPECT_EQ(r->heard_within(2.5, 5.0), 2);
}

TEST_P(EveryMethod, SendsOnlyWhenTheLeagueAllowsAndHearsItsOwnBroadcast) {
  auto r = robot(GetParam());
  r->decide(perception(-1.0), 0.0);
  EXPECT_FALSE(r->poll_send(0.0).has_value()) << "sent before any GameController packet";
  r->on_game_controller(game(spl::GcState::kInitial), 0.1);
  r->decide(perception(-1.0), 0.1);
  EXPECT_FALSE(r->poll_send(0.1).has_value()) << "sent in INITIAL";
  r->on_game_controller(game(spl::GcState::kReady), 0.2);
  std::optional<std::vector<std::uint8_t>> sent;
  for (double t = 0.2; t < 3.0 && !sent; t += 0.1) {
    r->decide(perception(-1.0), t);
    sent = r->poll_send(t);
  }
  ASSERT_TRUE(sent.has_value()) << "nothing sent in READY";
  EXPECT_FALSE(r->on_datagram(*sent, 3.0).has_value()) << "its own broadcast refused";
  EXPECT_EQ(r->heard_within(3.0, 0.5), 1);

  auto penalised = game(spl::GcState::kPlaying);
  penalised.teams[0].players[1].penalty = 4;  // player 2
  r->on_game_controller(penalised, 3.1);
  for (double t = 3.1; t < 8.0; t += 0.1) {
    r->decide(perception(-1.0), t);
    EXPECT_FALSE(r->poll_send(t).has_value()) << "sent while penalised at " << t;
  }
}

TEST_P(EveryMethod, ASpentBudgetHoldsSendsBackAndCountsThem) {
  auto r = robot(GetParam());
  r->on_game_controller(game(spl::GcState::kPlaying, 0), 0.0);
  for (double t = 0.0; t < 10.0; t += 0.1) {
    r->decide(perception(-1.0 + 0.2 * t), t);  // walking: a change every few cycles
    EXPECT_FALSE(r->poll_send(t).has_value()) << "sent beyond the budget at " << t;
  }
  EXPECT_GT(r->sends_held_by_budget(), 0u);
}

INSTANTIATE_TEST_SUITE_P(TeamRobot, EveryMethod,
                         ::testing::Values(team::AssignmentMethod::kClaims,
                                           team::AssignmentMethod::kPostsRoles,
                                           team::AssignmentMethod::kAuction),
                         [](const auto& info) { return std::string(team::method_name(info.param)); });

TEST(TeamRobot, RefusesAPlayerOutsideTheTeam) {
  TeamRobotConfig c;
  c.player = 4;
  c.team_size = 3;
  EXPECT_THROW(make_team_robot(c), std::invalid_argument);
  c.player = 3;
  EXPECT_NO_THROW(make_team_robot(c));
  c.team_size = 6;
  EXPECT_THROW(make_team_robot(c), std::invalid_argument);
}

}  // namespace
}  // namespace naoloop::team_robot
