// A recording of the demo, end to end with real processes (domains 160 and 161):
//   `naoloop demo --record` -> the file verifies here -> `naoloop replay` of its calibration samples
//   reaches `naoloop echo` on another domain -> `naoloop solve --from` recalibrates offline to the
//   demo's result -> the independent Node reader checks CRCs, indexes and counts and decodes every
//   message of every topic against its recorded schema, as this library decodes them.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "platform/dds/messages.h"
#include "platform/dds/topics.h"
#include "platform/recording/cdr_decode.h"
#include "platform/recording/idl_schema.h"
#include "platform/recording/mcap_reader.h"
#include "platform/recording/mcap_writer.h"
#include "platform/util/child_process.h"
#include "recording_test_support.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;
using recording::McapReader;
using recording::MessageView;
using test::json;
using test::run_for_stdout;
using test::ScratchDir;
using util::ChildProcess;

const std::string kNaoloop = std::string(NAOLOOP_BIN_DIR) + "/naoloop";
const std::string kSamplesTopic(dds::topics::kCalibrationSample.name);
constexpr std::size_t kCompared = 3;  // decoded messages per topic compared with the C++ decoding

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The first kCompared messages of `topic` as decoded by the Node checker, against this library's
// decoding of the same messages.
template <typename PubSubType>
void expect_node_decoding(const McapReader& reader, const std::string& topic, const json& node_topic) {
  std::size_t k = 0;
  recording::for_each_decoded<PubSubType>(reader, topic, [&](const auto& message, const MessageView&) {
    if (k < kCompared && k < node_topic["decoded"].size()) {
      SCOPED_TRACE(topic + " message " + std::to_string(k));
      test::expect_decoded(node_topic["decoded"][k]["message"], message);
    }
    ++k;
  });
  EXPECT_GE(node_topic["decoded"].size(), std::min<std::size_t>(k, kCompared)) << topic;
}

void expect_node_decoding_of(const McapReader& reader, const std::string& topic, const json& node_topic) {
  namespace t = dds::topics;
  if (topic == t::kJointState.name)
    return expect_node_decoding<msg::JointStatePubSubType>(reader, topic, node_topic);
  if (topic == t::kInertialState.name)
    return expect_node_decoding<msg::InertialStatePubSubType>(reader, topic, node_topic);
  if (topic == t::kCameraImage.name)
    return expect_node_decoding<msg::CameraImagePubSubType>(reader, topic, node_topic);
  if (topic == t::kMarkerDetection.name)
    return expect_node_decoding<msg::MarkerDetectionPubSubType>(reader, topic, node_topic);
  if (topic == t::kCalibrationCommand.name)
    return expect_node_decoding<msg::CalibrationCommandPubSubType>(reader, topic, node_topic);
  if (topic == t::kCalibrationSample.name)
    return expect_node_decoding<msg::CalibrationSamplePubSubType>(reader, topic, node_topic);
  if (topic == t::kCalibrationStatus.name)
    return expect_node_decoding<msg::CalibrationStatusPubSubType>(reader, topic, node_topic);
  if (topic == t::kCalibrationOffsets.name || topic == t::kCalibrationResult.name)
    return expect_node_decoding<msg::CalibrationOffsetsPubSubType>(reader, topic, node_topic);
  ADD_FAILURE() << "the recording holds a topic the project does not have: " << topic;
}

TEST(DemoRecording, TheDemoRecordedDecodesEverywhereReplaysIntoEchoAndRecalibratesOfflineToItsResult) {
  ScratchDir dir("demo");
  const std::string file = dir.file("demo.mcap");
  const std::string demo_json = dir.file("demo.json");
  const std::string solved_json = dir.file("solved.json");

  // --- the demo, recorded ---
  const auto demo_started = std::chrono::steady_clock::now();
  const auto [demo_status, demo_log] =
      run_for_stdout({kNaoloop, "demo", "--seed", "3", "--record", file, "--json", demo_json, "--domain",
                      "160", "--work-dir", dir.file("work")},
                     120000ms);
  const double demo_s = seconds_since(demo_started);
  ASSERT_EQ(demo_status, 0) << demo_log;
  EXPECT_NE(demo_log.find("recording: "), std::string::npos) << demo_log;
  ASSERT_TRUE(test::fs::exists(file)) << demo_log;
  EXPECT_FALSE(test::fs::exists(file + ".part"));
  std::cout << "demo with recording: " << demo_s << " s, " << test::fs::file_size(file) / 1e6 << " MB\n";

  const McapReader reader(file);
  const auto verification = reader.verify();
  ASSERT_TRUE(verification.ok()) << verification.problems.front();
  std::map<std::string, std::uint64_t> counts;
  for (const auto& [id, channel] : reader.channels()) {
    counts[channel.topic] = reader.statistics().channel_message_counts.count(id) != 0
                                ? reader.statistics().channel_message_counts.at(id)
                                : 0;
  }
  // Every topic of the calibration carried traffic in the demo, and the recorder heard it (the
  // motion loop's and the team's topics have no publisher in a calibration).
  namespace t = dds::topics;
  const dds::TopicSpec calibration_topics[] = {
      t::kJointState,        t::kInertialState,      t::kCameraImage,
      t::kMarkerDetection,   t::kCalibrationCommand, t::kCalibrationSample,
      t::kCalibrationStatus, t::kCalibrationOffsets, t::kCalibrationResult};
  for (const auto& spec : calibration_topics) {
    const std::string topic(spec.name);
    EXPECT_GT(counts[topic], 0u) << topic << " is missing from the recording";
    std::cout << "  " << topic << ": " << counts[topic] << " messages\n";
  }

  // The session's samples as this library decodes them.
  const auto samples = recording::read_all<msg::CalibrationSamplePubSubType>(reader, kSamplesTopic);
  std::ifstream demo_in(demo_json);
  const json demo = json::parse(demo_in);
  ASSERT_EQ(samples.size(), demo["samples"].get<std::size_t>()) << "one recorded sample per captured pose";

  // --- replay of the samples into `naoloop echo` on another domain ---
  ChildProcess echo({kNaoloop, "echo", kSamplesTopic, "--count", std::to_string(samples.size()),
                     "--timeout-s", "30", "--domain", "161"});
  const auto [replay_status, replay_out] =
      run_for_stdout({kNaoloop, "replay", file, "--topics", kSamplesTopic, "--rate", "0", "--wait-s", "10",
                      "--domain", "161"},
                     30000ms);
  EXPECT_EQ(replay_status, 0) << replay_out;
  EXPECT_NE(replay_out.find("replaying 1 topics"), std::string::npos) << replay_out;
  std::vector<json> echoed;
  while (echoed.size() < samples.size()) {
    auto line = echo.read_line(15000ms);
    if (!line) break;
    echoed.push_back(json::parse(*line));
  }
  ASSERT_EQ(echoed.size(), samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    SCOPED_TRACE("echoed sample " + std::to_string(i));
    EXPECT_EQ(echoed[i]["robot_id"], samples[i].robot_id());
    EXPECT_EQ(echoed[i]["session_id"], samples[i].session_id());
    EXPECT_EQ(echoed[i]["sample_index"], samples[i].sample_index());
    EXPECT_EQ(echoed[i]["stamp_ns"], samples[i].stamp_ns());
    EXPECT_EQ(echoed[i]["torso_pitch_rad"].get<double>(), samples[i].torso_pitch_rad());
    EXPECT_EQ(echoed[i]["detection"]["corners"].size(), samples[i].detection().corners().size());
  }
  EXPECT_EQ(echo.wait(5000ms).value_or(-1), 0);

  // --- offline recalibration: the same estimate as the solver service's ---
  const auto solve_started = std::chrono::steady_clock::now();
  const auto [solve_status, solve_out] =
      run_for_stdout({kNaoloop, "solve", "--from", file, "--json", solved_json}, 60000ms);
  std::cout << "naoloop solve --from: " << seconds_since(solve_started) << " s\n";
  EXPECT_EQ(solve_status, 0) << solve_out;
  EXPECT_NE(solve_out.find("robot nao-1, session " + samples.front().session_id() + " (" +
                           std::to_string(samples.size()) + " samples)"),
            std::string::npos)
      << solve_out;
  std::ifstream solved_in(solved_json);
  ASSERT_TRUE(solved_in) << solve_out;
  const json solved = json::parse(solved_in);
  EXPECT_EQ(solved["verdict"]["accepted"], demo["accepted"]);
  std::map<std::string, double> offline_deg;
  for (const auto& p : solved["parameters"]) {
    if (p["estimated"].get<bool>()) offline_deg[p["name"]] = p["estimate_deg"].get<double>();
  }
  ASSERT_EQ(offline_deg.size(), demo["params"].size()) << "the same parameters were estimated";
  for (const auto& p : demo["params"]) {
    const std::string name = p["name"];
    ASSERT_EQ(offline_deg.count(name), 1u) << name;
    EXPECT_NEAR(offline_deg[name], p["estimated_deg"].get<double>(), 1e-6) << name;
  }
  EXPECT_NEAR(solved["statistics"]["rms_px"].get<double>(), demo["rms_reprojection_px"].get<double>(), 1e-9);

  // --- the independent reader: CRCs, indexes, counts, and every message decoded from its schema ---
  // (last: without the npm packages the test is reported skipped after everything else passed)
  const std::string missing = test::node_checker_missing();
  if (!missing.empty()) GTEST_SKIP() << "the Node checker part: " << missing;
  const auto node_started = std::chrono::steady_clock::now();
  const json report = test::run_node_checker(file, {"--max-decoded", std::to_string(kCompared)}, 60s);
  std::cout << "Node checker: " << seconds_since(node_started) << " s\n";
  ASSERT_TRUE(report.value("ok", false)) << report["errors"].dump(2);
  ASSERT_EQ(report["topics"].size(), reader.channels().size());
  for (const auto& [topic, node_topic] : report["topics"].items()) {
    SCOPED_TRACE(topic);
    EXPECT_EQ(node_topic["count"].get<std::uint64_t>(), counts.at(topic));
    EXPECT_EQ(node_topic["decode_errors"], 0);
    EXPECT_EQ(node_topic["schema_encoding"], "omgidl");
    expect_node_decoding_of(reader, topic, node_topic);
  }
}

TEST(DemoRecording, SolvingFromARecordingWithoutSamplesIsABadInput) {
  ScratchDir dir("demo-nosamples");
  const std::string file = dir.file("joints.mcap");
  {
    recording::McapWriter w(file);
    const std::string type(dds::topics::kJointState.type_name);
    const auto channel = w.add_channel(w.add_schema(type, "omgidl", recording::omgidl_schema(type)),
                                       std::string(dds::topics::kJointState.name), "cdr", {});
    for (int i = 0; i < 3; ++i) {
      const auto bytes = test::wire_bytes(test::joint_state(i));
      w.write(channel, static_cast<std::uint32_t>(i), 1000u + i, 1000u + i, bytes.data(), bytes.size());
    }
    w.close();
  }
  // Its stdout and stderr together (run_command), to read the message.
  const auto solve = [&](const std::string& path) {
    return test::run_command({kNaoloop, "solve", "--from", path}, 20000ms);
  };
  const auto [status, out] = solve(file);
  EXPECT_EQ(status, 2) << out;
  EXPECT_NE(out.find(file + " holds no calibration samples (no messages on " + kSamplesTopic + ")"),
            std::string::npos)
      << out;
  // Not an MCAP file at all: also bad input, and said so.
  std::ofstream(dir.file("not.mcap")) << "hello";
  const auto [garbage_status, garbage_out] = solve(dir.file("not.mcap"));
  EXPECT_EQ(garbage_status, 2) << garbage_out;
  EXPECT_NE(garbage_out.find("not.mcap"), std::string::npos) << garbage_out;
  // --robot belongs to --from.
  const auto [usage_status, usage_out] =
      test::run_command({kNaoloop, "solve", "--samples", "x.json", "--robot", "nao-1"}, 20000ms);
  EXPECT_EQ(usage_status, 2) << usage_out;
}

}  // namespace
}  // namespace naoloop
