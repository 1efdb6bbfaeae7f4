// naoloop-behaviour as a process on DDS (domain 43): a pose, a team decision and PLAYING in, walk
// requests towards the post out; a pose that stops arriving (stale) makes it stand; a pose that is
// not one is refused and counted.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>

#include "platform/dds/messages.h"
#include "platform/dds/participant.h"
#include "platform/dds/topics.h"
#include "platform/util/child_process.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;
using util::ChildProcess;

const std::string kBin = NAOLOOP_BIN_DIR;
// RTPS allows domains 0..232 with the default port base (dds_options.h kMaxDomainId); 43 is used by
// no other test. The robot id is this test's own, so a sample of anyone else's is ignored.
constexpr int kDomain = 43;
constexpr int kPlayer = 4;
const char* const kRobot = "behaviour-test-4";

msg::RobotPose pose(double x_m, double y_m, double theta_rad, double variance_m2 = 0.01) {
  msg::RobotPose m;
  m.robot_id(kRobot);
  m.pose().x_m(x_m);
  m.pose().y_m(y_m);
  m.pose().theta_rad(theta_rad);
  m.covariance({variance_m2, 0, 0, 0, variance_m2, 0, 0, 0, 0.01});
  m.quality(0.9);
  return m;
}

// Player 4 is the Defender, its post at (-1, 0.5) facing +x; player 2 the Leader behind the centre.
msg::TeamDecision decision() {
  msg::TeamDecision m;
  m.robot_id(kRobot);
  m.player(kPlayer);
  for (auto& r : m.role_of_player()) r = msg::TEAM_ROLE_NONE;
  m.role_of_player()[1] = msg::TEAM_ROLE_GOALKEEPER;
  m.role_of_player()[2] = msg::TEAM_ROLE_LEADER;
  m.role_of_player()[kPlayer] = msg::TEAM_ROLE_DEFENDER;
  m.target_of_player()[2].x_m(-0.2);
  m.target_of_player()[kPlayer].x_m(-1.0);
  m.target_of_player()[kPlayer].y_m(0.5);
  return m;
}

msg::GameControl game(msg::TeamGameState state) {
  msg::GameControl m;
  m.robot_id(kRobot);
  m.state(state);
  m.team_number(5);
  return m;
}

struct Peer {
  dds::Participant participant{dds::DdsOptions(kDomain, "loopback"), "behaviour-test"};
  dds::RobotPoseWriter poses{participant, dds::topics::kRobotPose};
  dds::TeamDecisionWriter decisions{participant, dds::topics::kTeamDecision};
  dds::GameControlWriter games{participant, dds::topics::kGameControl};
  dds::WalkRequestReader requests{participant, dds::topics::kWalkRequest};

  bool matched(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      if (poses.matched_readers() >= 1 && decisions.matched_readers() >= 1 && games.matched_readers() >= 1 &&
          requests.matched_writers() >= 1)
        return true;
      std::this_thread::sleep_for(20ms);
    }
    return false;
  }
  // The first request of this robot that `wanted` accepts, calling `each_wait` between reads (the
  // test's pose stream), at most `timeout`.
  std::optional<msg::WalkRequest> request_where(const std::function<bool(const msg::WalkRequest&)>& wanted,
                                                const std::function<void()>& each_wait,
                                                std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      for (const auto& r : requests.take()) {
        if (r.robot_id() == kRobot && wanted(r)) return r;
      }
      each_wait();
      requests.wait_for_data(0.05);
    }
    return std::nullopt;
  }
};

bool stands(const msg::WalkRequest& r) {
  return r.mode() == msg::MOTION_STAND && r.forward_mps() == 0.0 && r.left_mps() == 0.0 &&
         r.turn_rad_s() == 0.0;
}

TEST(BehaviourProcess, WalksTowardsItsPostAndStandsWhenThePoseIsStale) {
  ChildProcess process({kBin + "/naoloop-behaviour", "--robot", kRobot, "--rate-hz", "20", "--pose-timeout-s",
                        "0.5", "--domain", std::to_string(kDomain)});
  ASSERT_TRUE(process.read_line(20000ms).has_value()) << process.how_it_ended();
  Peer peer;
  ASSERT_TRUE(peer.matched(20000ms));
  // Nothing received yet: it stands.
  const auto none = [] {};
  const auto first = peer.request_where([](const msg::WalkRequest&) { return true; }, none, 5000ms);
  ASSERT_TRUE(first.has_value());
  EXPECT_TRUE(stands(*first));

  // At (-3, 0) facing +x, the post (-1, 0.5) ahead and a little to the left.
  peer.games.write(game(msg::TEAM_GAME_PLAYING));
  peer.decisions.write(decision());
  const auto stream = [&] { peer.poses.write(pose(-3.0, 0.0, 0.0)); };
  const auto walking = peer.request_where(
      [](const msg::WalkRequest& r) { return r.mode() == msg::MOTION_WALK; }, stream, 10000ms);
  ASSERT_TRUE(walking.has_value());
  EXPECT_GT(walking->forward_mps(), 0.0);
  EXPECT_LE(walking->forward_mps(), 0.3);
  EXPECT_GT(walking->turn_rad_s(), 0.0);  // towards the post's side (left)
  EXPECT_EQ(walking->start_cycle(), 0u);

  // A pose that is not one: refused (the last good one stays until it is stale).
  for (int k = 0; k < 3; ++k) peer.poses.write(pose(std::nan(""), 0.0, 0.0));
  // No more poses: stale, it stands.
  const auto stood = peer.request_where(stands, none, 10000ms);
  ASSERT_TRUE(stood.has_value());
  EXPECT_GT(stood->request_id(), walking->request_id());

  EXPECT_EQ(process.stop(SIGTERM, 5000ms), 0);
  std::optional<nlohmann::json> stopped;
  while (auto line = process.read_line(1000ms)) stopped = nlohmann::json::parse(*line);
  ASSERT_TRUE(stopped.has_value());
  EXPECT_GE((*stopped)["poses_refused"].get<int>(), 1);
  EXPECT_LE((*stopped)["poses_refused"].get<int>(), 3);
  EXPECT_GE((*stopped)["walk_cycles"].get<int>(), 1);
  EXPECT_GE((*stopped)["stale_cycles"].get<int>(), 2);
  EXPECT_EQ((*stopped)["decisions"], 1);
}

}  // namespace
}  // namespace naoloop
