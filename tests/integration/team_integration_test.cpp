// naoloop-team with real UDP on 127.0.0.1 and DDS (loopback profile): a GameController packet is
// accepted and answered with return data, hostile GameController packets and team messages are
// counted by reason and dropped; five processes over DDS agree in the kick-off with Palang, and
// give, for each method, the figures of the in-process team on the same seed and loss (one robot
// code, one network model).
#include <gtest/gtest.h>
#include <signal.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "platform/dds/messages.h"
#include "platform/dds/participant.h"
#include "platform/dds/topics.h"
#include "platform/util/child_process.h"
#include "team/spl/game_control_data.h"
#include "team/spl/return_data.h"
#include "team/spl/team_message.h"
#include "team/spl/udp_socket.h"
#include "team/team_sim/channel_model.h"
#include "team/team_sim/in_process_run.h"
#include "team/team_sim/team_benchmark.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;
using util::ChildProcess;

const std::string kBin = NAOLOOP_BIN_DIR;
constexpr int kTeam = 7;

spl::GameControlData ready_game() {
  spl::GameControlData d;
  d.state = spl::GcState::kReady;
  d.kicking_team = kTeam;
  d.teams[0].team_number = kTeam;
  d.teams[0].message_budget = 1200;
  d.teams[1].team_number = kTeam + 1;
  return d;
}

msg::TeamPerception perception(std::uint32_t cycle) {
  msg::TeamPerception p;
  p.robot_id("nao-3");
  p.cycle(cycle);
  p.time_s(cycle * 0.1);
  p.pose().x_m(-1.5);
  p.pose().y_m(0.75);
  p.pose().theta_rad(0.25);
  p.pose_std_m(0.1);
  p.ball_seen(true);
  p.ball_x_m(0.5);
  p.ball_y_m(0.0);
  p.ball_age_s(0.2);
  return p;
}

TEST(TeamIntegration, GameControllerPacketIsAnsweredAndHostilePacketsAreCountedAndDropped) {
  spl::UdpSocket controller(spl::Endpoint{"127.0.0.1", 0});  // GameController: sends data, gets returns
  spl::UdpSocket teammates(spl::Endpoint{"127.0.0.1", 0});   // where the robot's team messages go
  ChildProcess team({kBin + "/naoloop-team", "--robot", "nao-3", "--player", "3", "--team",
                     std::to_string(kTeam), "--bind", "127.0.0.1", "--gc-port", "0", "--team-port", "0",
                     "--return-port", std::to_string(controller.local().port), "--team-dest",
                     teammates.local().to_string(), "--domain", "135"});
  const auto ready_line = team.read_line(20000ms);
  ASSERT_TRUE(ready_line.has_value()) << team.how_it_ended();
  const auto ready = nlohmann::json::parse(*ready_line);
  const spl::Endpoint gc_port{"127.0.0.1", ready.at("gc_port").get<std::uint16_t>()};
  const spl::Endpoint team_port{"127.0.0.1", ready.at("team_port").get<std::uint16_t>()};

  dds::Participant participant(dds::DdsOptions(135, "loopback"), "team-test");
  dds::TeamPerceptionWriter perceptions(participant, dds::topics::kTeamPerception);
  dds::TeamStateReader states(participant, dds::topics::kTeamState);
  dds::GameControlReader game_control(participant, dds::topics::kGameControl);
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while ((perceptions.matched_readers() < 1 || states.matched_writers() < 1 ||
          game_control.matched_writers() < 1) &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(20ms);
  ASSERT_GE(perceptions.matched_readers(), 1);

  // Hostile GameController packets, one per reason.
  auto good = spl::serialise_game_control(ready_game());
  std::vector<std::vector<std::uint8_t>> hostile_gc;
  hostile_gc.emplace_back(good.begin(), good.begin() + 60);  // truncated
  auto bad = good;
  bad[0] = 'X';
  hostile_gc.push_back(bad);  // bad header
  bad = good;
  bad[4] = 17;
  hostile_gc.push_back(bad);  // old version
  auto foreign = ready_game();
  foreign.teams[0].team_number = 3;
  foreign.kicking_team = 3;
  hostile_gc.push_back(spl::serialise_game_control(foreign));  // foreign team
  bad = good;
  bad[10] = 9;
  hostile_gc.push_back(bad);  // state out of range
  for (const auto& packet : hostile_gc) ASSERT_TRUE(controller.send_to(gc_port, packet));
  ASSERT_TRUE(controller.send_to(gc_port, good));

  // Hostile team messages, one per reason, and one valid message of player 2.
  spl::TeamMessage m;
  m.team = kTeam;
  m.player = 2;
  m.x_m = 1.0;
  const auto valid = spl::encode_team_message(m);
  std::vector<std::vector<std::uint8_t>> hostile_team;
  hostile_team.emplace_back(valid.begin(), valid.begin() + 10);  // truncated
  hostile_team.emplace_back(200, 0x4e);                          // over-size
  auto other = m;
  other.team = kTeam + 1;
  hostile_team.push_back(spl::encode_team_message(other));  // foreign team
  other = m;
  other.player = 9;
  hostile_team.push_back(spl::encode_team_message(other));  // bad player
  auto range = valid;
  range[8] = 42;
  hostile_team.push_back(range);  // intention out of range
  for (const auto& packet : hostile_team) ASSERT_TRUE(teammates.send_to(team_port, packet));
  ASSERT_TRUE(teammates.send_to(team_port, valid));
  std::this_thread::sleep_for(200ms);

  // One team cycle: the robot decides, publishes its state, answers the GameController.
  perceptions.write(perception(1));
  std::optional<spl::ReturnData> returned;
  const auto until = std::chrono::steady_clock::now() + 10s;
  while (!returned && std::chrono::steady_clock::now() < until) {
    if (auto d = controller.receive(200ms)) {
      const auto parsed = spl::parse_return_data(d->bytes, kTeam);
      ASSERT_TRUE(parsed.ok) << spl::drop_reason_name(parsed.reason);
      returned = parsed.value;
    }
  }
  ASSERT_TRUE(returned.has_value()) << "no return data";
  EXPECT_EQ(returned->player, 3);
  EXPECT_EQ(returned->team, kTeam);
  EXPECT_NEAR(returned->pose_x_mm, -1500.0f, 1.0f);
  EXPECT_NEAR(returned->pose_y_mm, 750.0f, 1.0f);
  EXPECT_NEAR(returned->ball_age_s, 0.2f, 1e-4f);

  // In READY the robot sends its own team message to the team destination.
  std::optional<spl::TeamMessage> own;
  while (!own) {
    auto d = teammates.receive(3000ms);
    ASSERT_TRUE(d.has_value()) << "no team message from the robot";
    const auto parsed = spl::decode_team_message(d->bytes, kTeam, 5);
    ASSERT_TRUE(parsed.ok) << spl::drop_reason_name(parsed.reason);
    own = parsed.value;
  }
  EXPECT_EQ(own->player, 3);
  EXPECT_NEAR(own->x_m, -1.5, 0.001);

  std::optional<msg::TeamState> state;
  const auto state_until = std::chrono::steady_clock::now() + 10s;
  while (!state && std::chrono::steady_clock::now() < state_until) {
    states.wait_for_data(0.2);
    for (const auto& s : states.take()) state = s;
  }
  ASSERT_TRUE(state.has_value());
  EXPECT_EQ(state->gc_packets_received(), 1u);
  EXPECT_EQ(state->gc_packets_dropped(), hostile_gc.size());
  EXPECT_EQ(state->messages_received(), 1u);
  EXPECT_EQ(state->messages_dropped(), hostile_team.size());
  EXPECT_TRUE(state->ball_seen());

  std::optional<msg::GameControl> gc;
  const auto gc_until = std::chrono::steady_clock::now() + 10s;
  while (!gc && std::chrono::steady_clock::now() < gc_until) {
    game_control.wait_for_data(0.2);
    for (const auto& g : game_control.take()) gc = g;
  }
  ASSERT_TRUE(gc.has_value());
  EXPECT_EQ(gc->state(), msg::TEAM_GAME_READY);
  EXPECT_TRUE(gc->our_kickoff());
  EXPECT_EQ(gc->message_budget(), 1200);
  EXPECT_EQ(gc->opponent_team_number(), kTeam + 1);

  EXPECT_EQ(team.stop(SIGTERM, 5000ms), 0);
  std::optional<nlohmann::json> stopped;
  while (auto line = team.read_line(1000ms)) stopped = nlohmann::json::parse(*line);
  ASSERT_TRUE(stopped.has_value());
  EXPECT_EQ((*stopped)["gc_drops"], "truncated=1 bad_header=1 old_version=1 foreign_team=1 field_range=1");
  EXPECT_EQ((*stopped)["team_drops"], "truncated=1 wrong_size=1 foreign_team=1 bad_player=1 field_range=1");
  EXPECT_GE((*stopped)["returns_sent"].get<int>(), 1);
}

msg::RobotPose robot_pose(double x_m, double var_x_m2, double var_y_m2) {
  msg::RobotPose p;
  p.robot_id("nao-3");
  p.pose().x_m(x_m);
  p.pose().y_m(-1.0);
  p.pose().theta_rad(0.5);
  std::array<double, 9> c{};
  c[0] = var_x_m2;
  c[4] = var_y_m2;
  c[8] = 0.01;
  p.covariance(c);
  p.quality(0.9);
  p.particle_count(300);
  return p;
}

// The team state of cycle `cycle`, after writing its perception (and `pose` first, if given), or
// nullopt if none came within 10 s.
std::optional<msg::TeamState> state_of_cycle(dds::TeamPerceptionWriter& perceptions,
                                             dds::TeamStateReader& states, std::uint32_t cycle) {
  perceptions.write(perception(cycle));
  const auto until = std::chrono::steady_clock::now() + 10s;
  while (std::chrono::steady_clock::now() < until) {
    states.wait_for_data(0.2);
    for (const auto& s : states.take()) {
      if (s.cycle() == cycle) return s;
    }
  }
  return std::nullopt;
}

// naoloop/robot_pose, where a localization publishes it, is the robot's own pose and its spread
// (the larger eigenvalue of the x-y covariance) in place of the perception's; a sample that is not
// a pose is refused and counted; an estimate not renewed for --pose-timeout-cycles cycles gives
// way to the perception's pose again.
TEST(TeamIntegration, TheLocalizationsPoseReplacesThePerceptionsWhileItIsRenewed) {
  ChildProcess team({kBin + "/naoloop-team", "--robot", "nao-3", "--player", "3", "--team",
                     std::to_string(kTeam), "--bind", "127.0.0.1", "--gc-port", "0", "--team-port", "0",
                     "--pose-timeout-cycles", "5", "--domain", "146"});
  ASSERT_TRUE(team.read_line(20000ms).has_value()) << team.how_it_ended();
  dds::Participant participant(dds::DdsOptions(146, "loopback"), "team-pose-test");
  dds::TeamPerceptionWriter perceptions(participant, dds::topics::kTeamPerception);
  dds::RobotPoseWriter poses(participant, dds::topics::kRobotPose);
  dds::TeamStateReader states(participant, dds::topics::kTeamState);
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while ((perceptions.matched_readers() < 1 || poses.matched_readers() < 1 || states.matched_writers() < 1) &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(20ms);
  ASSERT_GE(poses.matched_readers(), 1);

  std::uint32_t cycle = 1;
  auto state = state_of_cycle(perceptions, states, cycle++);
  ASSERT_TRUE(state.has_value());
  EXPECT_FALSE(state->pose_from_localization());
  EXPECT_DOUBLE_EQ(state->pose().x_m(), -1.5);

  // The estimate is sent until a cycle uses it (best effort: one may be lost), at most 50 cycles.
  for (int tries = 0; tries < 50 && !(state && state->pose_from_localization()); ++tries) {
    poses.write(robot_pose(2.0, 0.04, 0.01));
    std::this_thread::sleep_for(20ms);
    state = state_of_cycle(perceptions, states, cycle++);
    ASSERT_TRUE(state.has_value());
  }
  ASSERT_TRUE(state->pose_from_localization()) << "the localization's pose was never used";
  EXPECT_DOUBLE_EQ(state->pose().x_m(), 2.0);
  EXPECT_DOUBLE_EQ(state->pose().y_m(), -1.0);
  EXPECT_DOUBLE_EQ(state->pose().theta_rad(), 0.5);
  EXPECT_NEAR(state->pose_std_m(), 0.2, 1e-12);

  // Not poses: refused, the last valid estimate stays in use while it is fresh.
  auto nan_pose = robot_pose(std::nan(""), 0.04, 0.01);
  auto negative = robot_pose(1.0, -0.04, 0.01);
  poses.write(nan_pose);
  poses.write(negative);
  std::this_thread::sleep_for(100ms);
  state = state_of_cycle(perceptions, states, cycle++);
  ASSERT_TRUE(state.has_value());
  EXPECT_DOUBLE_EQ(state->pose().x_m(), 2.0);

  // Five cycles without a new estimate: the perception's pose again.
  for (int k = 0; k < 5; ++k) {
    state = state_of_cycle(perceptions, states, cycle++);
    ASSERT_TRUE(state.has_value());
  }
  EXPECT_FALSE(state->pose_from_localization());
  EXPECT_DOUBLE_EQ(state->pose().x_m(), -1.5);

  EXPECT_EQ(team.stop(SIGTERM, 5000ms), 0);
  std::optional<nlohmann::json> stopped;
  while (auto line = team.read_line(1000ms)) stopped = nlohmann::json::parse(*line);
  ASSERT_TRUE(stopped.has_value());
  EXPECT_EQ((*stopped)["robot_poses_refused"], 2);
}

TEST(TeamIntegration, FiveProcessesOverDdsAgreeInTheKickOffWithPalang) {
  const std::string out = ::testing::TempDir() + "/sim_team_kickoff.json";
  ChildProcess sim({kBin + "/naoloop", "sim-team", "--scenario", "kickoff", "--seconds", "45", "--json", out,
                    "--domain", "136"},
                   false);
  const auto status = sim.wait(90000ms);
  ASSERT_TRUE(status.has_value()) << "sim-team did not finish in 90 s";
  ASSERT_EQ(*status, 0) << sim.how_it_ended();
  std::ifstream file(out);
  const auto j = nlohmann::json::parse(file);
  EXPECT_EQ(j["missed_decisions"], 0);
  EXPECT_EQ(j["hash_mismatches"], 0);
  EXPECT_EQ(j["cycles"], 450);
  EXPECT_DOUBLE_EQ(j["sync_rate"].get<double>(), 1.0);
  EXPECT_EQ(j["cycles_two_leaders"], 0);
  EXPECT_EQ(j["cycles_two_keepers"], 0);
  EXPECT_EQ(j["cycles_without_leader"], 0);
  EXPECT_GT(j["palang_cycles"].get<int>(), 50) << "nobody went to the Palang post after our kick-off";
  EXPECT_GE(j["playing_role_cycles"]["GoalKeeper"].get<int>(), 150);
  // The budget is spent, never exceeded.
  EXPECT_EQ(j["over_budget"], 0);
  EXPECT_LE(j["messages_sent"].get<int>(), j["message_budget"].get<int>());
  EXPECT_GT(j["budget_used"].get<double>(), 0.5);
}

// The team figures of an in-process run of `method` on world seed `seed` at `loss_percent` over
// `seconds`, as bench-team's in-process benchmark builds it.
std::map<std::string, double> in_process_figures(team::AssignmentMethod method, std::uint64_t seed,
                                                 int loss_percent, double seconds) {
  team_sim::InProcessConfig run;
  run.method = method;
  run.world.seed = seed;
  run.world.script = team_sim::default_script(seconds);
  run.world.opponents = true;  // as sim-team without --no-opponents
  run.channel.loss_rate = loss_percent / 100.0;
  run.channel.message_budget = -1;
  run.channel.seed = team_sim::channel_seed(seed, loss_percent);
  return team_sim::team_figures(team_sim::run_in_process(run).metrics);
}

struct MethodOnDomain {
  const char* method;
  const char* domain;  // each instance its own, so that ctest -j runs them side by side
};

class SameRunInProcessAndOverDds : public ::testing::TestWithParam<MethodOnDomain> {};

// Five processes over DDS, a relay on UDP and the GameController's packets lost on their way give
// the in-process team's figures to the last cycle: the robots run the same code on the same bytes,
// through the same channel model drawn from the same seed.
TEST_P(SameRunInProcessAndOverDds, GivesTheSameTeamFigures) {
  const std::string method = GetParam().method;
  team::AssignmentMethod m{};
  ASSERT_TRUE(team::method_from_name(method, &m));
  const std::string out = ::testing::TempDir() + "/sim_team_same_" + method + ".json";
  ChildProcess sim({kBin + "/naoloop", "sim-team", "--method", method, "--loss", "30", "--seed", "4",
                    "--seconds", "100", "--json", out, "--domain", GetParam().domain},
                   false);
  const auto status = sim.wait(120000ms);
  ASSERT_TRUE(status.has_value()) << "sim-team did not finish in 120 s";
  ASSERT_EQ(*status, 0) << sim.how_it_ended();
  std::ifstream file(out);
  const auto over_dds = nlohmann::json::parse(file);
  EXPECT_EQ(over_dds["missed_decisions"], 0);
  EXPECT_GT(over_dds["gc_packets_lost"].get<int>(), 0) << "the GameController's packets were never lost";
  const auto in_process = in_process_figures(m, 4, 30, 100.0);
  for (const auto& [key, value] : in_process) {
    if (!std::isfinite(value)) {
      EXPECT_TRUE(over_dds[key].is_null()) << key;
      continue;
    }
    EXPECT_NEAR(over_dds[key].get<double>(), value, 1e-9) << method << " " << key;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryMethod, SameRunInProcessAndOverDds,
                         ::testing::Values(MethodOnDomain{"claims", "143"},
                                           MethodOnDomain{"posts_roles", "144"},
                                           MethodOnDomain{"auction", "145"}),
                         [](const auto& info) { return std::string(info.param.method); });

}  // namespace
}  // namespace naoloop
