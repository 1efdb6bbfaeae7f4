// Typed writer and reader over the loopback profile, in one process.
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "platform/dds/json_codec.h"
#include "platform/dds/messages.h"

namespace naoloop::dds {
namespace {

using namespace std::chrono_literals;

// Waits until `predicate` holds or `timeout` passes; bounded polling.
template <typename Predicate>
bool eventually(Predicate predicate, std::chrono::milliseconds timeout = 5000ms) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (predicate()) return true;
    std::this_thread::sleep_for(10ms);
  }
  return predicate();
}

msg::CalibrationOffsets offsets(const std::string& robot, unsigned version) {
  msg::CalibrationOffsets m;
  m.robot_id(robot);
  m.version(version);
  m.station_id("test-station");
  std::array<double, 25> joint{};
  joint[8] = 0.001 * version;
  m.joint_offset_rad(joint);
  m.accepted(true);
  m.verdict("accepted");
  return m;
}

TEST(PubSub, ReliableSamplesArriveInOrderWithTheirKey) {
  Participant participant(DdsOptions{101, "loopback"}, "pubsub-test");
  CalibrationStatusWriter writer(participant, topics::kCalibrationStatus);
  CalibrationStatusReader reader(participant, topics::kCalibrationStatus);
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1 && reader.matched_writers() == 1; }));
  for (unsigned i = 0; i < 20; ++i) {
    msg::CalibrationStatus status;
    status.robot_id(i % 2 ? "nao-1" : "nao-2");
    status.command_id(i);
    status.state(msg::STATE_MOVING);
    ASSERT_TRUE(writer.write(status));
  }
  std::vector<msg::CalibrationStatus> received;
  ASSERT_TRUE(eventually([&] {
    for (auto& s : reader.take()) received.push_back(s);
    return received.size() == 20;
  }));
  std::map<std::string, unsigned> last;
  for (const auto& s : received) {
    auto it = last.find(s.robot_id());
    if (it != last.end()) {
      EXPECT_GT(s.command_id(), it->second);
    }
    last[s.robot_id()] = s.command_id();
    EXPECT_EQ(s.robot_id(), s.command_id() % 2 ? "nao-1" : "nao-2");
  }
}

TEST(PubSub, LateReaderReceivesTheLatestOffsetsOfEveryRobot) {
  Participant station(DdsOptions{102, "loopback"}, "station");
  CalibrationOffsetsWriter writer(station, topics::kCalibrationOffsets);
  constexpr int kRobots = 70;  // more than a whole league's worth of robots on one topic
  for (int r = 0; r < kRobots; ++r) {
    for (unsigned v = 1; v <= 3; ++v) ASSERT_TRUE(writer.write(offsets("nao-" + std::to_string(r), v)));
  }
  Participant robot(DdsOptions{102, "loopback"}, "late-robot");
  CalibrationOffsetsReader reader(robot, topics::kCalibrationOffsets);
  std::map<std::string, unsigned> latest;
  ASSERT_TRUE(eventually(
      [&] {
        for (auto& m : reader.take()) latest[m.robot_id()] = std::max(latest[m.robot_id()], m.version());
        return latest.size() == kRobots;
      },
      10000ms))
      << latest.size();
  for (const auto& [robot_id, version] : latest) EXPECT_EQ(version, 3u) << robot_id;
}

TEST(PubSub, CallbackReaderAndJsonViewCarryEveryField) {
  Participant participant(DdsOptions{103, "loopback"}, "json-test");
  std::mutex mutex;
  std::vector<nlohmann::ordered_json> seen;
  auto reader = make_json_reader(participant, topics::kJointState, [&](const nlohmann::ordered_json& j) {
    std::lock_guard<std::mutex> lock(mutex);
    seen.push_back(j);
  });
  JointStateWriter writer(participant, topics::kJointState);
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));
  msg::JointState m;
  m.robot_id("nao-9");
  m.stamp_ns(123456789);
  std::array<double, 25> q{};
  q[1] = 0.25;  // HeadPitch
  m.position_rad(q);
  ASSERT_TRUE(eventually([&] {
    writer.write(m);  // best effort: repeat until one arrives
    std::lock_guard<std::mutex> lock(mutex);
    return !seen.empty();
  }));
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_EQ(seen[0]["robot_id"], "nao-9");
  EXPECT_EQ(seen[0]["stamp_ns"], 123456789u);
  EXPECT_DOUBLE_EQ(seen[0]["position_rad"]["HeadPitch"].get<double>(), 0.25);
  EXPECT_EQ(seen[0]["position_rad"].size(), 25u);
}

TEST(PubSub, LargeImagesCrossSharedMemory) {
  Participant participant(DdsOptions{104, "loopback"}, "image-test");
  CameraImageWriter writer(participant, topics::kCameraImage);
  CameraImageReader reader(participant, topics::kCameraImage);
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));
  msg::CameraImage image;
  image.robot_id("nao-3");
  image.camera(msg::CAMERA_BOTTOM);
  image.width_px(1280);
  image.height_px(960);
  image.format(msg::PIXEL_YUV422);
  std::vector<uint8_t> data(1280 * 960 * 2);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<uint8_t>(i * 31 + 7);
  image.data(data);
  std::vector<msg::CameraImage> got;
  ASSERT_TRUE(eventually([&] {
    writer.write(image);
    for (auto& m : reader.take()) got.push_back(m);
    return !got.empty();
  }));
  EXPECT_EQ(got[0].data(), data);
  EXPECT_EQ(got[0].camera(), msg::CAMERA_BOTTOM);
}

// A simulated match of five robots with the station runs more than 32 participants on one domain:
// the last ones (ids 32 and up) must still find each other, not only the first 32 (the loopback
// profile's initial peers reach ids 0..63).
TEST(PubSub, TheFortiethParticipantOnTheHostFindsTheThirtyNinth) {
  std::vector<std::unique_ptr<Participant>> crowd;
  for (int k = 0; k < 38; ++k)
    crowd.push_back(std::make_unique<Participant>(DdsOptions{106, "loopback"}, "crowd-" + std::to_string(k)));
  Participant writer_side(DdsOptions{106, "loopback"}, "crowd-writer");
  Participant reader_side(DdsOptions{106, "loopback"}, "crowd-reader");
  RobotPoseWriter writer(writer_side, topics::kRobotPose);
  RobotPoseReader reader(reader_side, topics::kRobotPose);
  EXPECT_TRUE(
      eventually([&] { return writer.matched_readers() == 1 && reader.matched_writers() == 1; }, 10000ms));
}

}  // namespace
}  // namespace naoloop::dds
