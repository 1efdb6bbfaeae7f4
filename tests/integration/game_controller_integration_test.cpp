// naoloop game-controller as a process: the half's packets received on 127.0.0.1, parsed as a robot
// parses them (spl::parse_game_control, RoboCupGameControlData v18), and their sequence of states,
// kick-offs, penalties and score checked; bad options exit 2.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <tuple>
#include <vector>

#include "platform/util/child_process.h"
#include "team/spl/game_control_data.h"
#include "team/spl/udp_socket.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;
using util::ChildProcess;

const std::string kBin = NAOLOOP_BIN_DIR;
constexpr int kTeam = 5;

// state, kicking team, our player 3 penalised, our score, their score
using Phase = std::tuple<spl::GcState, int, bool, int, int>;

Phase phase_of(const spl::GameControlData& d) {
  const spl::TeamInfo* ours = d.team(kTeam);
  const spl::TeamInfo* theirs = d.team(kTeam + 1);
  return {d.state, d.kicking_team, ours->players[2].penalty != spl::kPenaltyNone, ours->score, theirs->score};
}

TEST(GameControllerCommand, SendsTheHalfOnLoopbackInOrder) {
  spl::UdpSocket receiver(spl::Endpoint{"127.0.0.1", 0});
  const int port = receiver.local().port;
  // 10 s of script, a packet every 0.02 s: 500 packets in 10 s.
  ChildProcess process({kBin + "/naoloop", "game-controller", "--script", "half", "--seconds", "10",
                        "--period-s", "0.02", "--port", std::to_string(port), "--team",
                        std::to_string(kTeam)});
  std::vector<Phase> phases;
  int packets = 0, refused = 0;
  int last_number = -1;
  bool numbers_in_order = true;
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (std::chrono::steady_clock::now() < deadline) {
    const auto datagram = receiver.receive(process.running() ? 500ms : 200ms);
    if (!datagram) {
      if (!process.running()) break;
      continue;
    }
    const auto parsed = spl::parse_game_control(datagram->bytes, kTeam);
    if (!parsed.ok) {
      ++refused;
      continue;
    }
    ++packets;
    numbers_in_order = numbers_in_order && parsed.value.packet_number == ((last_number + 1) & 0xff);
    last_number = parsed.value.packet_number;
    EXPECT_TRUE(parsed.value.first_half);
    const Phase now = phase_of(parsed.value);
    if (phases.empty() || phases.back() != now) phases.push_back(now);
  }
  EXPECT_EQ(process.wait(5000ms), 0) << process.how_it_ended();
  EXPECT_EQ(refused, 0);
  EXPECT_EQ(packets, 500);
  EXPECT_TRUE(numbers_in_order);
  using S = spl::GcState;
  const std::vector<Phase> expected = {
      {S::kInitial, kTeam, false, 0, 0},     {S::kReady, kTeam, false, 0, 0},
      {S::kSet, kTeam, false, 0, 0},         {S::kPlaying, kTeam, false, 0, 0},
      {S::kPlaying, kTeam, true, 0, 0},      {S::kPlaying, kTeam, false, 0, 0},
      {S::kReady, kTeam + 1, false, 1, 0},   {S::kSet, kTeam + 1, false, 1, 0},
      {S::kPlaying, kTeam + 1, false, 1, 0}, {S::kFinished, kTeam + 1, false, 1, 0}};
  EXPECT_EQ(phases, expected);
}

TEST(GameControllerCommand, RefusesBadOptionsWithExitCodeTwo) {
  for (const std::vector<std::string>& args : {std::vector<std::string>{"--script", "half", "--seconds", "5"},
                                               std::vector<std::string>{"--script", "quarter"},
                                               std::vector<std::string>{"--script", "half", "--port", "0"},
                                               std::vector<std::string>{"--seconds", "60"}}) {
    std::vector<std::string> command = {kBin + "/naoloop", "game-controller"};
    command.insert(command.end(), args.begin(), args.end());
    ChildProcess process(command);
    EXPECT_EQ(process.wait(10000ms), 2) << args.back();
  }
}

}  // namespace
}  // namespace naoloop
