// The match world behind its LoLA sockets: two robots served to test clients in this process, in
// lockstep; one client leaves some frames unanswered.
#include "motion/match_world/world_lola_server.h"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <set>
#include <sstream>
#include <thread>

#include "match_world_test_support.h"
#include "platform/robot/nao_joints.h"
#include "platform/util/input_error.h"
#include "robot_io/lola/codec.h"
#include "robot_io/lola/frame_stream.h"

namespace naoloop::match_world {
namespace {

using testing::test_config;

// A temporary directory for the sockets, removed with them.
struct SocketDir {
  std::string path;
  SocketDir() {
    char name[] = "/tmp/naoloop_world_XXXXXX";
    path = ::mkdtemp(name);
  }
  ~SocketDir() { ::rmdir(path.c_str()); }
};

// What a robot's software sends for frame i (0-based): standing, its head turning.
lola::ActuatorFrame answer_for(std::uint64_t frame) {
  lola::ActuatorFrame a;
  a.position_rad = robot::standing_pose_rad();
  a.position_rad[robot::index(robot::Joint::kHeadYaw)] = 0.4 * std::sin(0.07 * static_cast<double>(frame));
  a.stiffness.fill(1.0);
  return a;
}

// The same command as the world takes it off the wire (LoLA's numbers are float32).
physics::JointCommandFrame as_received(const lola::ActuatorFrame& a) {
  physics::JointCommandFrame command;
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
    command.position_rad[i] = static_cast<float>(a.position_rad[i]);
    command.stiffness[i] = static_cast<float>(a.stiffness[i]);
  }
  return command;
}

struct ClientRecord {
  std::uint64_t frames = 0;
  std::string body_id;
  std::string head_id;
};

// Connects to `path`, retrying while the socket is not there yet (at most 10 s); nullptr if never.
std::unique_ptr<lola::FrameStream> connect_when_there(const std::string& path) {
  for (int attempt = 0; attempt < 1000; ++attempt) {
    try {
      return lola::connect_lola(path);
    } catch (const std::runtime_error&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  return nullptr;
}

// A robot's side: connects (connect_when_there), answers every frame but those in `skip`, until the
// world closes the socket (or 5 s without a frame).
void run_client(const std::string& path, const std::set<std::uint64_t>& skip, ClientRecord& record) {
  const std::unique_ptr<lola::FrameStream> stream = connect_when_there(path);
  if (!stream) return;
  try {
    while (const auto bytes = stream->read(std::chrono::milliseconds(5000))) {
      const lola::SensorFrame frame = lola::decode_sensor_frame(*bytes);
      record.body_id = frame.robot_config.body_id;
      record.head_id = frame.robot_config.head_id;
      if (skip.count(record.frames) == 0)
        stream->write(lola::encode_actuator_frame(answer_for(record.frames)));
      ++record.frames;
    }
  } catch (const std::runtime_error&) {  // the world closed the socket: done
  }
}

TEST(WorldLolaServer, EachRobotGetsOneFramePerCycleAndAMissingAnswerIsAMissedCycle) {
  const SocketDir dir;
  MatchWorld world(test_config(2));
  WorldServerConfig config;
  config.lola_dir = dir.path;
  config.cycles = 150;
  config.answer_timeout_cycles = 25;  // 300 ms: only the skipped answers miss
  config.wait_for_robots_s = 20.0;
  ClientRecord first, second;
  std::thread a(run_client, socket_path(dir.path, 1), std::set<std::uint64_t>{}, std::ref(first));
  std::thread b(run_client, socket_path(dir.path, 2), std::set<std::uint64_t>{40, 41, 90}, std::ref(second));
  util::StopSignal stop;
  std::ostringstream out;
  const WorldServerResult result = serve_match_world(config, world, stop, out);
  a.join();
  b.join();
  ASSERT_EQ(result.cycles, 150u);
  ASSERT_EQ(result.robots.size(), 2u);
  EXPECT_EQ(first.frames, 150u);
  EXPECT_EQ(second.frames, 150u);
  EXPECT_EQ(first.body_id, body_id(1));
  EXPECT_EQ(second.body_id, body_id(2));
  EXPECT_EQ(second.head_id, head_id(2));
  EXPECT_EQ(result.robots[0].cycles, 150u);
  EXPECT_EQ(result.robots[0].answered, 150u);
  EXPECT_EQ(result.robots[0].missed, 0u);
  EXPECT_EQ(result.robots[1].cycles, 150u);
  EXPECT_EQ(result.robots[1].answered, 147u);
  EXPECT_EQ(result.robots[1].missed, 3u);
  EXPECT_EQ(result.robots[1].before_first_answer, 0u);
  EXPECT_FALSE(world.truth().robots[0].fallen);
}

// A robot whose software stops reading (stuck at start-up, say) does not stop the world: once its
// socket's buffer fills, its frames are skipped (counted; as missed cycles once it has answered),
// and the robot that reads gets every frame. (Were the world to wait for it, the reader closes after 10 s,
// which makes this test fail rather than hang.)
TEST(WorldLolaServer, ARobotThatStopsReadingHoldsUpNobody) {
  const SocketDir dir;
  MatchWorld world(test_config(2));
  WorldServerConfig config;
  config.lola_dir = dir.path;
  config.cycles = 400;
  config.answer_timeout_cycles = 1;
  config.wait_for_robots_s = 20.0;
  std::atomic<bool> served{false};
  ClientRecord reader;
  std::thread a(run_client, socket_path(dir.path, 1), std::set<std::uint64_t>{}, std::ref(reader));
  std::thread b([&] {
    const auto stuck = connect_when_there(socket_path(dir.path, 2));  // and never reads
    for (int waited_ms = 0; waited_ms < 10000 && !served; waited_ms += 10)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
  });
  util::StopSignal stop;
  std::ostringstream out;
  const WorldServerResult result = serve_match_world(config, world, stop, out);
  served = true;
  a.join();
  b.join();
  ASSERT_EQ(result.robots.size(), 2u);
  EXPECT_EQ(result.robots[0].cycles, 400u);
  EXPECT_EQ(result.robots[0].missed, 0u);
  EXPECT_GT(result.robots[1].skipped_before_first_answer, 0u);  // it never answered
  EXPECT_EQ(result.robots[1].skipped, 0u);
  EXPECT_EQ(result.robots[1].cycles + result.robots[1].skipped_before_first_answer, 400u);
}

TEST(WorldLolaServer, TheServedWorldIsTheWorldCommandedInProcess) {
  const SocketDir dir;
  MatchWorld served(test_config(2));
  WorldServerConfig config;
  config.lola_dir = dir.path;
  config.cycles = 100;
  config.answer_timeout_cycles = 100;
  config.wait_for_robots_s = 20.0;
  ClientRecord first, second;
  std::thread a(run_client, socket_path(dir.path, 1), std::set<std::uint64_t>{}, std::ref(first));
  std::thread b(run_client, socket_path(dir.path, 2), std::set<std::uint64_t>{}, std::ref(second));
  util::StopSignal stop;
  std::ostringstream out;
  serve_match_world(config, served, stop, out);
  a.join();
  b.join();
  // The answer to frame i is applied in cycle i, for every robot.
  MatchWorld direct(test_config(2));
  for (std::uint64_t i = 0; i < 100; ++i) {
    for (int r = 0; r < 2; ++r) direct.set_command(r, as_received(answer_for(i)));
    direct.step_cycle();
  }
  const WorldTruth x = served.truth(), y = direct.truth();
  for (int r = 0; r < 2; ++r) {
    EXPECT_TRUE(x.robots[r].torso_in_world.matrix() == y.robots[r].torso_in_world.matrix()) << "robot " << r;
    EXPECT_TRUE(x.robots[r].com_in_world == y.robots[r].com_in_world) << "robot " << r;
    EXPECT_TRUE(served.sensors(r).position_rad == direct.sensors(r).position_rad) << "robot " << r;
  }
}

TEST(WorldLolaServer, WithoutClientsTheWorldRunsAndNothingWaits) {
  const SocketDir dir;
  MatchWorld world(test_config(1));
  WorldServerConfig config;
  config.lola_dir = dir.path;
  config.cycles = 20;
  config.progress_every_cycles = 10;
  util::StopSignal stop;
  std::ostringstream out;
  const WorldServerResult result = serve_match_world(config, world, stop, out);
  EXPECT_EQ(result.cycles, 20u);
  EXPECT_EQ(result.robots[0].cycles, 0u);  // no frame sent to nobody
  EXPECT_NE(out.str().find("sim-world: cycle 20"), std::string::npos) << out.str();
}

TEST(WorldLolaServer, AMissingDirectoryIsAnInputError) {
  MatchWorld world(test_config(1));
  WorldServerConfig config;
  config.lola_dir = "/nonexistent/naoloop";
  util::StopSignal stop;
  std::ostringstream out;
  EXPECT_THROW(serve_match_world(config, world, stop, out), util::InputError);
}

}  // namespace
}  // namespace naoloop::match_world
