// The calibration samples of a recording for `naoloop solve --from` (common/calibration/wire/
// recorded_samples.h), without DDS: grouping by robot and session, the latest session, repeats of a
// resumed session, the errors that name what the file holds, and the conversion the solver uses.
#include "calibration/wire/recorded_samples.h"

#include <gtest/gtest.h>

#include "calibration/wire/calibration_codec.h"
#include "platform/dds/topics.h"
#include "platform/recording/idl_schema.h"
#include "platform/recording/mcap_reader.h"
#include "platform/recording/mcap_writer.h"
#include "recording_test_support.h"

namespace naoloop {
namespace {

using recording::McapReader;
using test::ScratchDir;
using wire::pick_recorded_session;
using wire::read_recorded_sessions;

constexpr std::uint64_t kT0 = 1'700'000'000'000'000'000ull;

msg::CalibrationSample sample(const std::string& robot, const std::string& session, std::uint32_t index,
                              int variant = 0) {
  msg::CalibrationSample m = test::calibration_sample(static_cast<int>(index) + 100 * variant);
  m.robot_id(robot);
  m.session_id(session);
  m.sample_index(index);
  return m;
}

// A recording of calibration samples (and a joint state stream) as the recorder writes it: one
// message every 10 ms in the order given.
class Recording {
 public:
  explicit Recording(const std::string& path) : writer_(path) {
    const std::string type(dds::topics::kCalibrationSample.type_name);
    samples_ = writer_.add_channel(writer_.add_schema(type, "omgidl", recording::omgidl_schema(type)),
                                   std::string(dds::topics::kCalibrationSample.name), "cdr", {});
    const std::string joint_type(dds::topics::kJointState.type_name);
    joints_ =
        writer_.add_channel(writer_.add_schema(joint_type, "omgidl", recording::omgidl_schema(joint_type)),
                            std::string(dds::topics::kJointState.name), "cdr", {});
  }
  void add(const msg::CalibrationSample& m) { put(samples_, test::wire_bytes(m)); }
  void add_joint_state(int i) { put(joints_, test::wire_bytes(test::joint_state(i))); }
  void close() { writer_.close(); }

 private:
  void put(std::uint16_t channel, const std::vector<std::uint8_t>& bytes) {
    const std::uint64_t t = kT0 + 10'000'000ull * sequence_;
    writer_.write(channel, sequence_++, t, t, bytes.data(), bytes.size());
  }
  recording::McapWriter writer_;
  std::uint16_t samples_ = 0;
  std::uint16_t joints_ = 0;
  std::uint32_t sequence_ = 0;
};

// Robot nao-1: session "b" (3 samples), then session "a" (2 samples), then "a" resumed: its two
// stored samples again (the second one changed, as a retaken pose would be) and one new one.
// Robot nao-2: session "z" (1 sample), between them.
std::string write_two_robots(const ScratchDir& dir) {
  const std::string path = dir.file("two_robots.mcap");
  Recording r(path);
  for (std::uint32_t i = 0; i < 3; ++i) r.add(sample("nao-1", "b", i));
  r.add_joint_state(0);
  r.add(sample("nao-1", "a", 0));
  r.add(sample("nao-1", "a", 1));
  r.add(sample("nao-2", "z", 0));
  r.add(sample("nao-1", "a", 0));
  r.add(sample("nao-1", "a", 1, 1));
  r.add(sample("nao-1", "a", 2));
  r.close();
  return path;
}

std::string error_of(const wire::RecordedSessions& sessions, const std::string& robot,
                     const std::string& session) {
  try {
    pick_recorded_session(sessions, robot, session, "rec.mcap");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(RecordedSamples, GroupsByRobotAndSessionAndKeepsTheLastCopyOfAnIndex) {
  ScratchDir dir("recorded-samples");
  const McapReader reader(write_two_robots(dir));
  const auto sessions = read_recorded_sessions(reader);
  EXPECT_EQ(sessions.messages, 9u);
  ASSERT_EQ(sessions.by_robot.size(), 2u);
  const auto& nao1 = sessions.by_robot.at("nao-1");
  ASSERT_EQ(nao1.size(), 2u);
  EXPECT_EQ(nao1[0].session_id, "b");  // in order of their last sample
  EXPECT_EQ(nao1[1].session_id, "a");
  EXPECT_EQ(nao1[1].messages, 5u);
  ASSERT_EQ(nao1[1].samples.size(), 3u);
  EXPECT_EQ(nao1[1].samples.at(1).stamp_ns(), sample("nao-1", "a", 1, 1).stamp_ns());  // the later copy
  EXPECT_EQ(sessions.by_robot.at("nao-2").front().samples.size(), 1u);
}

TEST(RecordedSamples, PicksTheLatestSessionOfTheNamedRobot) {
  ScratchDir dir("recorded-samples-pick");
  const McapReader reader(write_two_robots(dir));
  const auto sessions = read_recorded_sessions(reader);
  EXPECT_EQ(pick_recorded_session(sessions, "nao-1", "", "rec.mcap").session_id, "a");
  EXPECT_EQ(pick_recorded_session(sessions, "nao-1", "b", "rec.mcap").samples.size(), 3u);
  EXPECT_EQ(pick_recorded_session(sessions, "nao-2", "", "rec.mcap").session_id, "z");

  // Two robots and none named: the error lists them.
  const std::string which = error_of(sessions, "", "");
  EXPECT_NE(which.find("rec.mcap holds the samples of 2 robots"), std::string::npos) << which;
  EXPECT_NE(which.find("--robot"), std::string::npos) << which;
  EXPECT_NE(which.find("nao-1 (2 sessions, 6 samples)"), std::string::npos) << which;
  EXPECT_NE(which.find("nao-2 (1 session, 1 samples)"), std::string::npos) << which;
  const std::string robot = error_of(sessions, "nao-9", "");
  EXPECT_NE(robot.find("no samples of robot 'nao-9'"), std::string::npos) << robot;
  EXPECT_NE(robot.find("nao-2"), std::string::npos) << robot;
  const std::string session = error_of(sessions, "nao-1", "c");
  EXPECT_NE(session.find("no session 'c' of robot 'nao-1'"), std::string::npos) << session;
  EXPECT_NE(session.find("a (3 samples)"), std::string::npos) << session;
  EXPECT_NE(session.find("b (3 samples)"), std::string::npos) << session;
}

TEST(RecordedSamples, OneRobotNeedsNoName) {
  ScratchDir dir("recorded-samples-one");
  const std::string path = dir.file("one.mcap");
  Recording r(path);
  r.add(sample("nao-5", "s1", 1));
  r.add(sample("nao-5", "s1", 0));
  r.close();
  const McapReader reader(path);
  const auto sessions = read_recorded_sessions(reader);
  const auto& session = pick_recorded_session(sessions, "", "", path);
  EXPECT_EQ(session.robot_id, "nao-5");
  // Converted as the solver converts them, in index order.
  const calibration::SampleSet set = wire::to_sample_set(session);
  EXPECT_EQ(set.robot_id, "nao-5");
  ASSERT_EQ(set.samples.size(), 2u);
  const calibration::CalibrationSample expected = wire::to_calibration_sample(sample("nao-5", "s1", 0));
  EXPECT_EQ(set.samples[0].id, expected.id);
  EXPECT_EQ(set.samples[0].camera, expected.camera);
  EXPECT_EQ(set.samples[0].joint_angles_rad, expected.joint_angles_rad);
  ASSERT_EQ(set.samples[0].corners.size(), expected.corners.size());
  EXPECT_EQ(set.samples[0].corners.front().uv_px, expected.corners.front().uv_px);
  EXPECT_EQ(set.samples[1].id, wire::to_calibration_sample(sample("nao-5", "s1", 1)).id);
}

TEST(RecordedSamples, ARecordingWithoutSamplesSaysSo) {
  ScratchDir dir("recorded-samples-none");
  const std::string path = dir.file("joints.mcap");
  Recording r(path);
  for (int i = 0; i < 5; ++i) r.add_joint_state(i);
  r.close();
  // The samples channel exists (with no messages), like a recorder that heard no session.
  const McapReader reader(path);
  const auto sessions = read_recorded_sessions(reader);
  EXPECT_TRUE(sessions.by_robot.empty());
  const std::string none = error_of(sessions, "", "");
  EXPECT_NE(none.find("rec.mcap holds no calibration samples"), std::string::npos) << none;
  EXPECT_NE(none.find(std::string(dds::topics::kCalibrationSample.name)), std::string::npos) << none;
}

TEST(RecordedSamples, ACornerIdOrImageSizePastAnIntIsRefusedNotReadAsNegative) {
  // The wire's 32-bit unsigned fields in the solver's int: 4294967295 read as an int is -1.
  const auto refusal = [](const msg::CalibrationSample& m) -> std::string {
    try {
      wire::to_calibration_sample(m);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  msg::CalibrationSample corner = sample("nao-5", "s1", 4);
  corner.detection().corners().at(1).id(4294967295u);
  EXPECT_EQ(refusal(corner), "sample 4: detection.corners[1].id must be at most 2147483647, got 4294967295");
  msg::CalibrationSample width = sample("nao-5", "s1", 5);
  width.detection().width_px(2147483648u);
  EXPECT_EQ(refusal(width), "sample 5: detection.width_px must be at most 2147483647, got 2147483648");
  msg::CalibrationSample height = sample("nao-5", "s1", 6);
  height.detection().height_px(4294967295u);
  EXPECT_EQ(refusal(height), "sample 6: detection.height_px must be at most 2147483647, got 4294967295");
  EXPECT_EQ(refusal(sample("nao-5", "s1", 4)), "");
}

}  // namespace
}  // namespace naoloop
