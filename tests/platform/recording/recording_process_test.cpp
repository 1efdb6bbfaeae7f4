// `naoloop record`, `replay` and `bag` as separate processes on loopback (domains 150-159):
// what the test publishes is what the file holds, byte for byte and as decoded by the Node
// checker; a replay reproduces the recorded payloads exactly and `naoloop echo` sees it; a
// recorder killed with SIGKILL leaves a file that `bag recover` repairs; the size and duration
// limits end a recording by themselves; info and export report the file.
#include <gtest/gtest.h>
#include <signal.h>

#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "platform/dds/messages.h"
#include "platform/dds/participant.h"
#include "platform/dds/raw_recorder.h"
#include "platform/dds/raw_topics.h"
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

dds::DdsOptions on_domain(int domain) {
  dds::DdsOptions options;
  options.domain_id = domain;
  options.profile = "loopback";
  return options;
}

// Waits (bounded) for the first stdout line of a process that announces itself.
std::string wait_for_line(ChildProcess& process, std::chrono::milliseconds timeout = 15000ms) {
  auto line = process.read_line(timeout);
  return line.value_or("");
}

template <typename Predicate>
bool eventually(Predicate predicate, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (predicate()) return true;
    std::this_thread::sleep_for(20ms);
  }
  return predicate();
}

// Payload bytes per topic, in file order.
std::map<std::string, std::vector<std::vector<std::uint8_t>>> payloads(const std::string& path) {
  std::map<std::string, std::vector<std::vector<std::uint8_t>>> out;
  McapReader(path).for_each_message(
      {}, [&](const MessageView& m) { out[m.channel->topic].emplace_back(m.data, m.data + m.size); });
  return out;
}

// One writer per project topic in this (test) process, samples from recording_test_support.h.
struct Publisher {
  explicit Publisher(int domain)
      : participant(on_domain(domain), "recording-test-publisher"),
        joints(participant, dds::topics::kJointState),
        inertial(participant, dds::topics::kInertialState),
        images(participant, dds::topics::kCameraImage),
        detections(participant, dds::topics::kMarkerDetection),
        commands(participant, dds::topics::kCalibrationCommand),
        samples(participant, dds::topics::kCalibrationSample),
        status(participant, dds::topics::kCalibrationStatus),
        offsets(participant, dds::topics::kCalibrationOffsets) {}

  bool all_matched() const {
    return joints.matched_readers() > 0 && inertial.matched_readers() > 0 && images.matched_readers() > 0 &&
           detections.matched_readers() > 0 && commands.matched_readers() > 0 &&
           samples.matched_readers() > 0 && status.matched_readers() > 0 && offsets.matched_readers() > 0;
  }

  // n samples of every type, paced so that best-effort streams are not overrun.
  void publish(int n) {
    for (int i = 0; i < n; ++i) {
      joints.write(test::joint_state(i));
      inertial.write(test::inertial_state(i));
      if (i % 4 == 0) images.write(test::camera_image(i / 4, 320, 240));
      detections.write(test::marker_detection(i));
      commands.write(test::calibration_command(i));
      samples.write(test::calibration_sample(i));
      status.write(test::calibration_status(i));
      offsets.write(test::calibration_offsets(i));  // one robot each: keep-last 1 keeps them all
      std::this_thread::sleep_for(8ms);
    }
    for (auto* w : {&detections.get(), &commands.get(), &samples.get(), &status.get(), &offsets.get()}) {
      w->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0));
    }
    std::this_thread::sleep_for(300ms);  // best-effort samples in flight
  }

  dds::Participant participant;
  dds::JointStateWriter joints;
  dds::InertialStateWriter inertial;
  dds::CameraImageWriter images;
  dds::MarkerDetectionWriter detections;
  dds::CalibrationCommandWriter commands;
  dds::CalibrationSampleWriter samples;
  dds::CalibrationStatusWriter status;
  dds::CalibrationOffsetsWriter offsets;
};

// Every recorded payload must be the wire bytes of one published sample, in order.
template <typename Make>
std::size_t expect_published_bytes(const std::vector<std::vector<std::uint8_t>>& recorded, int n, Make make) {
  std::size_t next = 0;
  for (const auto& bytes : recorded) {
    while (next < static_cast<std::size_t>(n) && test::wire_bytes(make(static_cast<int>(next))) != bytes)
      ++next;
    EXPECT_LT(next, static_cast<std::size_t>(n)) << "a recorded payload matches no published sample";
    ++next;
  }
  return recorded.size();
}

TEST(RecordProcess, RecordsWhatWasPublishedByteForByteAndNodeDecodesIt) {
  ScratchDir dir("record");
  const std::string file = dir.file("session.mcap");
  ChildProcess recorder({kNaoloop, "record", "-o", file, "--chunk-size-kb", "64", "--domain", "150"}, true);
  const std::string all = "recording " + std::to_string(dds::topics::kAll.size()) + " topics to";
  ASSERT_EQ(wait_for_line(recorder).rfind(all, 0), 0u);
  Publisher publisher(150);
  ASSERT_TRUE(eventually([&] { return publisher.all_matched(); }, 10000ms))
      << "the recorder's readers never matched";
  std::this_thread::sleep_for(300ms);
  constexpr int kN = 40;
  publisher.publish(kN);
  EXPECT_TRUE(test::fs::exists(file + ".part"));
  ASSERT_EQ(recorder.stop(SIGINT, 10000ms), 0);
  ASSERT_TRUE(test::fs::exists(file));
  EXPECT_FALSE(test::fs::exists(file + ".part"));

  const McapReader reader(file);
  const auto verification = reader.verify();
  EXPECT_TRUE(verification.ok()) << (verification.problems.empty() ? "" : verification.problems.front());
  EXPECT_GT(reader.chunk_indexes().size(), 1u);
  for (const auto& c : reader.chunk_indexes()) EXPECT_EQ(c.compression, "zstd");
  const auto recorded = payloads(file);
  // Reliable topics: every sample, exactly.
  EXPECT_EQ(expect_published_bytes(recorded.at("naoloop/marker_detection"), kN, test::marker_detection), kN);
  EXPECT_EQ(expect_published_bytes(recorded.at("naoloop/calibration_command"), kN, test::calibration_command),
            kN);
  EXPECT_EQ(expect_published_bytes(recorded.at("naoloop/calibration_sample"), kN, test::calibration_sample),
            kN);
  EXPECT_EQ(expect_published_bytes(recorded.at("naoloop/calibration_status"), kN, test::calibration_status),
            kN);
  EXPECT_EQ(expect_published_bytes(recorded.at("naoloop/calibration_offsets"), kN, test::calibration_offsets),
            kN);
  // Best effort by design: nearly every sample on loopback, and each one intact.
  EXPECT_GE(expect_published_bytes(recorded.at("naoloop/joint_state"), kN, test::joint_state), kN * 9 / 10);
  EXPECT_GE(expect_published_bytes(recorded.at("naoloop/inertial_state"), kN, test::inertial_state),
            kN * 9 / 10);
  EXPECT_GE(expect_published_bytes(recorded.at("naoloop/camera_image"), kN / 4,
                                   [](int i) { return test::camera_image(i, 320, 240); }),
            kN / 4 - 3);

  // Schemas, and the QoS the test's writers had, as channel metadata.
  const std::map<std::string, eprosima::fastdds::dds::DataWriterQos> qos = {
      {"naoloop/joint_state", publisher.joints.get().get_qos()},
      {"naoloop/inertial_state", publisher.inertial.get().get_qos()},
      {"naoloop/camera_image", publisher.images.get().get_qos()},
      {"naoloop/marker_detection", publisher.detections.get().get_qos()},
      {"naoloop/calibration_command", publisher.commands.get().get_qos()},
      {"naoloop/calibration_sample", publisher.samples.get().get_qos()},
      {"naoloop/calibration_status", publisher.status.get().get_qos()},
      {"naoloop/calibration_offsets", publisher.offsets.get().get_qos()}};
  for (const auto& [id, channel] : reader.channels()) {
    const auto* schema = reader.schema_of(channel);
    ASSERT_NE(schema, nullptr);
    EXPECT_EQ(schema->encoding, "omgidl");
    EXPECT_EQ(channel.message_encoding, "cdr");
    EXPECT_EQ(channel.metadata.at("dds_type"), schema->name);
    EXPECT_EQ(channel.metadata.at("qos_source"), "discovery");
    const auto& writer = qos.at(channel.topic);
    const bool reliable = writer.reliability().kind == eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS;
    EXPECT_EQ(channel.metadata.at("reliability"), reliable ? "RELIABLE" : "BEST_EFFORT") << channel.topic;
    const bool durable = writer.durability().kind == eprosima::fastdds::dds::TRANSIENT_LOCAL_DURABILITY_QOS;
    EXPECT_EQ(channel.metadata.at("durability"), durable ? "TRANSIENT_LOCAL" : "VOLATILE") << channel.topic;
  }
  EXPECT_EQ(reader.channels().size(), 8u);
  EXPECT_EQ(reader.schemas().size(), 8u);  // one per type

  // The independent reading.
  const std::string missing = test::node_checker_missing();
  if (!missing.empty()) GTEST_SKIP() << missing;
  const auto report = test::run_node_checker(file);
  ASSERT_TRUE(report["ok"].get<bool>()) << report["errors"].dump(2);
  const auto& topics = report["topics"];
  for (const auto& [topic, messages] : recorded) {
    EXPECT_EQ(topics[topic]["count"], messages.size()) << topic;
  }
  const auto check = [&](const std::string& topic, auto make) {
    std::size_t next = 0;
    for (const auto& d : topics[topic]["decoded"]) {
      // Match by the sample's own counter: best-effort topics may miss one.
      const auto& m = d["message"];
      while (next < static_cast<std::size_t>(kN)) {
        const auto expected = make(static_cast<int>(next++));
        if (json(test::u64_text(expected.stamp_ns())) == m["stamp_ns"]) {
          test::expect_decoded(m, expected);
          break;
        }
      }
    }
  };
  check("naoloop/joint_state", test::joint_state);
  check("naoloop/inertial_state", test::inertial_state);
  check("naoloop/calibration_status", test::calibration_status);
  check("naoloop/calibration_offsets", test::calibration_offsets);
  for (int i = 0; i < kN; ++i) {
    test::expect_decoded(topics["naoloop/calibration_sample"]["decoded"][i]["message"],
                         test::calibration_sample(i));
    test::expect_decoded(topics["naoloop/marker_detection"]["decoded"][i]["message"],
                         test::marker_detection(i));
    test::expect_decoded(topics["naoloop/calibration_command"]["decoded"][i]["message"],
                         test::calibration_command(i));
  }
}

// A recording made without DDS, as the recorder would have made it (wire bytes), 0.6 s long.
void write_source_recording(const std::string& path, int n) {
  recording::McapWriter w(path);
  std::map<std::string, std::uint16_t> channels;
  const std::uint64_t t0 = 1'700'000'000'000'000'000ull;
  const auto put = [&](const dds::TopicSpec& spec, const std::vector<std::uint8_t>& bytes, int i) {
    const std::string topic(spec.name);
    if (channels.count(topic) == 0) {
      const std::string type(spec.type_name);
      channels[topic] =
          w.add_channel(w.add_schema(type, "omgidl", recording::omgidl_schema(type)), topic, "cdr", {});
    }
    const std::uint64_t t = t0 + 15'000'000ull * static_cast<unsigned>(i);
    w.write(channels[topic], static_cast<std::uint32_t>(i), t, t, bytes.data(), bytes.size());
  };
  for (int i = 0; i < n; ++i) {
    put(dds::topics::kJointState, test::wire_bytes(test::joint_state(i)), i);
    put(dds::topics::kInertialState, test::wire_bytes(test::inertial_state(i)), i);
    if (i % 4 == 0) put(dds::topics::kCameraImage, test::wire_bytes(test::camera_image(i, 320, 240)), i);
    put(dds::topics::kMarkerDetection, test::wire_bytes(test::marker_detection(i)), i);
    put(dds::topics::kCalibrationSample, test::wire_bytes(test::calibration_sample(i)), i);
    put(dds::topics::kCalibrationStatus, test::wire_bytes(test::calibration_status(i)), i);
  }
  w.close();
}

TEST(ReplayProcess, ARecordThenReplayRoundTripGivesByteIdenticalPayloads) {
  ScratchDir dir("replay");
  const std::string source = dir.file("source.mcap");
  const std::string again = dir.file("again.mcap");
  constexpr int kN = 40;
  write_source_recording(source, kN);

  ChildProcess recorder({kNaoloop, "record", "-o", again, "--domain", "151"}, true);
  ASSERT_EQ(wait_for_line(recorder).rfind("recording", 0), 0u);
  const auto started = std::chrono::steady_clock::now();
  const auto [status, out] =
      run_for_stdout({kNaoloop, "replay", source, "--rate", "2", "--wait-s", "10", "--domain", "151"});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("replaying 6 topics"), std::string::npos) << out;
  // 0.585 s of recording at twice the pace, plus discovery: the timing was kept, not rushed.
  EXPECT_GT(seconds, 0.29);
  std::this_thread::sleep_for(300ms);
  ASSERT_EQ(recorder.stop(SIGINT, 10000ms), 0);

  const auto original = payloads(source);
  const auto replayed = payloads(again);
  for (const char* topic :
       {"naoloop/marker_detection", "naoloop/calibration_sample", "naoloop/calibration_status"}) {
    ASSERT_EQ(replayed.count(topic), 1u) << topic;
    EXPECT_TRUE(replayed.at(topic) == original.at(topic)) << topic << ": reliable payloads differ";
  }
  for (const char* topic : {"naoloop/joint_state", "naoloop/inertial_state", "naoloop/camera_image"}) {
    ASSERT_EQ(replayed.count(topic), 1u) << topic;
    const auto& a = original.at(topic);
    const auto& b = replayed.at(topic);
    EXPECT_GE(b.size() * 10, a.size() * 9) << topic;
    std::size_t next = 0;  // a best-effort replay may miss samples, never alter them
    for (const auto& bytes : b) {
      while (next < a.size() && a[next] != bytes) ++next;
      EXPECT_LT(next, a.size()) << topic << ": a replayed payload is not in the recording";
      ++next;
    }
  }
}

TEST(ReplayProcess, EchoSeesTheReplayedTraffic) {
  ScratchDir dir("echo");
  const std::string source = dir.file("source.mcap");
  constexpr int kN = 10;
  write_source_recording(source, kN);
  ChildProcess echo({kNaoloop, "echo", "calibration_status", "--count", std::to_string(kN), "--timeout-s",
                     "20", "--domain", "152"});
  const auto [status, out] = run_for_stdout({kNaoloop, "replay", source, "--topics", "calibration_status",
                                             "--rate", "0", "--wait-s", "10", "--domain", "152"});
  EXPECT_EQ(status, 0) << out;
  std::vector<json> lines;
  while (lines.size() < static_cast<std::size_t>(kN)) {
    auto line = echo.read_line(10000ms);
    if (!line) break;
    lines.push_back(json::parse(*line));
  }
  ASSERT_EQ(lines.size(), static_cast<std::size_t>(kN));
  for (int i = 0; i < kN; ++i) {
    const auto expected = test::calibration_status(i);
    EXPECT_EQ(lines[i]["message"], expected.message());
    EXPECT_EQ(lines[i]["command_id"], expected.command_id());
    EXPECT_EQ(lines[i]["stamp_ns"], expected.stamp_ns());
  }
  EXPECT_EQ(echo.wait(5000ms).value_or(-1), 0);
}

TEST(RecordProcess, AFileLeftByAKilledRecorderIsRecoveredUpToItsLastChunk) {
  ScratchDir dir("kill");
  const std::string file = dir.file("killed.mcap");
  ChildProcess recorder({kNaoloop, "record", "-o", file, "--topics", "calibration_status,marker_detection",
                         "--chunk-span-s", "0.1", "--domain", "153"},
                        true);
  ASSERT_EQ(wait_for_line(recorder).rfind("recording 2 topics", 0), 0u);
  dds::Participant participant(on_domain(153), "recording-test-kill");
  dds::CalibrationStatusWriter status(participant, dds::topics::kCalibrationStatus);
  dds::MarkerDetectionWriter detections(participant, dds::topics::kMarkerDetection);
  ASSERT_TRUE(
      eventually([&] { return status.matched_readers() > 0 && detections.matched_readers() > 0; }, 10000ms));
  std::this_thread::sleep_for(300ms);
  constexpr int kN = 150;
  for (int i = 0; i < kN; ++i) {
    status.write(test::calibration_status(i));
    detections.write(test::marker_detection(i));
    std::this_thread::sleep_for(2ms);
  }
  status.get().wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0));
  detections.get().wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0));
  // While the recorder runs, its .part file already recovers to everything: every sample reached
  // a complete chunk within a few chunk spans.
  const auto recoverable = [&] {
    test::fs::copy_file(file + ".part", dir.file("copy.mcap.part"),
                        test::fs::copy_options::overwrite_existing);
    return recording::recover(dir.file("copy.mcap.part"), dir.file("copy.mcap")).messages;
  };
  EXPECT_TRUE(eventually([&] { return recoverable() == 2u * kN; }, 10000ms));
  EXPECT_EQ(recorder.stop(SIGKILL, 5000ms), 128 + SIGKILL);
  ASSERT_FALSE(test::fs::exists(file));
  ASSERT_TRUE(test::fs::exists(file + ".part"));
  EXPECT_THROW(McapReader{file + ".part"}, recording::McapError);

  const auto [recover_status, recover_out] = run_for_stdout({kNaoloop, "bag", "recover", file});
  ASSERT_EQ(recover_status, 0) << recover_out;
  ASSERT_TRUE(test::fs::exists(file));
  const auto [check_status, check_out] = run_for_stdout({kNaoloop, "bag", "check", file});
  EXPECT_EQ(check_status, 0) << check_out;
  const auto recovered = payloads(file);
  EXPECT_EQ(expect_published_bytes(recovered.at("naoloop/calibration_status"), kN, test::calibration_status),
            kN);
  EXPECT_EQ(expect_published_bytes(recovered.at("naoloop/marker_detection"), kN, test::marker_detection), kN);
  // Recovering again refuses to overwrite.
  EXPECT_EQ(run_for_stdout({kNaoloop, "bag", "recover", file + ".part"}).status, 2);

  const std::string missing = test::node_checker_missing();
  if (!missing.empty()) GTEST_SKIP() << missing;
  const auto report = test::run_node_checker(file);
  EXPECT_TRUE(report["ok"].get<bool>()) << report["errors"].dump(2);
  EXPECT_EQ(report["topics"]["naoloop/calibration_status"]["count"], kN);
}

TEST(RecordProcess, SizeAndDurationLimitsEndARecordingByThemselves) {
  ScratchDir dir("limits");
  {
    const std::string file = dir.file("sized.mcap");
    ChildProcess recorder({kNaoloop, "record", "-o", file, "--topics", "camera_image", "--max-size", "1",
                           "--zstd-level", "0", "--domain", "154"},
                          true);
    ASSERT_EQ(wait_for_line(recorder).rfind("recording 1 topics", 0), 0u);
    dds::Participant participant(on_domain(154), "recording-test-limits");
    dds::CameraImageWriter images(participant, dds::topics::kCameraImage);
    ASSERT_TRUE(eventually([&] { return images.matched_readers() > 0; }, 10000ms));
    std::this_thread::sleep_for(300ms);
    for (int i = 0; i < 40 && recorder.running(); ++i) {
      images.write(test::camera_image(i, 320, 240));  // 153.6 kB each
      std::this_thread::sleep_for(20ms);
    }
    EXPECT_EQ(recorder.wait(10000ms).value_or(-1), 0) << "the recorder did not stop at its size limit";
    const McapReader reader(file);
    EXPECT_LE(reader.file_size(), 1'000'000u + 4096u);
    EXPECT_GE(reader.statistics().message_count, 4u);
    EXPECT_LE(reader.statistics().message_count, 7u);
  }
  {
    const std::string file = dir.file("timed.mcap");
    const auto started = std::chrono::steady_clock::now();
    const auto [status, out] =
        run_for_stdout({kNaoloop, "record", "-o", file, "--duration", "1", "--domain", "155"});
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    EXPECT_EQ(status, 0) << out;
    EXPECT_GE(seconds, 1.0);
    EXPECT_LT(seconds, 10.0);
    EXPECT_EQ(McapReader(file).statistics().message_count, 0u);
  }
}

TEST(BagProcess, InfoAndExportReportTheRecording) {
  ScratchDir dir("bag");
  const std::string source = dir.file("source.mcap");
  constexpr int kN = 40;
  write_source_recording(source, kN);

  const auto [info_status, info_out] = run_for_stdout({kNaoloop, "bag", "info", source, "--json"});
  ASSERT_EQ(info_status, 0) << info_out;
  const auto info = json::parse(info_out);
  EXPECT_EQ(info["message_count"], 5 * kN + kN / 4);
  EXPECT_NEAR(info["duration_s"].get<double>(), 0.015 * (kN - 1), 1e-9);
  EXPECT_EQ(info["chunks"]["compression"]["zstd"], info["chunks"]["count"]);
  std::map<std::string, json> topics;
  for (const auto& t : info["topics"]) topics[t["topic"]] = t;
  EXPECT_EQ(topics.size(), 6u);
  EXPECT_EQ(topics["naoloop/joint_state"]["type"], "naoloop::msg::JointState");
  EXPECT_EQ(topics["naoloop/joint_state"]["message_count"], kN);
  EXPECT_NEAR(topics["naoloop/joint_state"]["frequency_hz"].get<double>(), 66.67, 0.01);
  EXPECT_EQ(topics["naoloop/camera_image"]["message_count"], kN / 4);
  EXPECT_EQ(run_for_stdout({kNaoloop, "bag", "info", source}).status, 0);

  const std::string csv = dir.file("joints.csv");
  const auto [export_status, export_out] =
      run_for_stdout({kNaoloop, "bag", "export", source, "--topic", "joint_state", "--csv", csv});
  ASSERT_EQ(export_status, 0) << export_out;
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  std::vector<std::string> columns;
  for (std::stringstream s(header); s.good();) {
    std::string c;
    std::getline(s, c, ',');
    columns.push_back(c);
  }
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin());
  };
  ASSERT_LT(column("position_rad.LKneePitch"), columns.size()) << header;
  ASSERT_LT(column("sequence_number"), columns.size()) << header;
  EXPECT_EQ(columns.front(), "log_time_ns");
  int rows = 0;
  for (std::string line; std::getline(in, line); ++rows) {
    std::vector<std::string> fields;
    for (std::stringstream s(line); s.good();) {
      std::string f;
      std::getline(s, f, ',');
      fields.push_back(f);
    }
    ASSERT_EQ(fields.size(), columns.size());
    EXPECT_EQ(fields[column("sequence_number")], std::to_string(test::joint_state(rows).sequence_number()));
  }
  EXPECT_EQ(rows, kN);

  // The status messages hold commas and quotes: exported quoted.
  const std::string status_csv = dir.file("status.csv");
  ASSERT_EQ(run_for_stdout({kNaoloop, "bag", "export", source, "--topic", "naoloop/calibration_status",
                            "--csv", status_csv})
                .status,
            0);
  std::ifstream status_in(status_csv);
  const std::string text((std::istreambuf_iterator<char>(status_in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"step 0, with \"\"quotes\"\", commas\""), std::string::npos) << text.substr(0, 400);
}

TEST(RawTopics, EveryCatalogueTopicCanBeRecordedWithItsSchema) {
  for (const auto& spec : dds::topics::kAll) {
    EXPECT_TRUE(dds::has_raw_type(spec.type_name)) << spec.type_name << ": add it to dds/raw_topics.cpp";
    EXPECT_NE(recording::omgidl_schema(spec.type_name).find("struct"), std::string::npos) << spec.type_name;
  }
  ScratchDir dir("catalogue");
  dds::RecorderOptions options;
  options.output = dir.file("all.mcap");
  dds::Recorder recorder(on_domain(159), options);
  EXPECT_TRUE(recorder.skipped().empty());
  EXPECT_EQ(recorder.topics().size(), dds::topics::kAll.size());
  recorder.close();
  EXPECT_EQ(McapReader(options.output).statistics().message_count, 0u);
}

TEST(BagProcess, BadInputExitsWithUsageError) {
  ScratchDir dir("bad");
  const std::string text = dir.file("not.mcap");
  std::ofstream(text) << "hello, this is not MCAP at all\n";
  EXPECT_EQ(run_for_stdout({kNaoloop, "bag", "info", text}).status, 2);
  EXPECT_EQ(run_for_stdout({kNaoloop, "bag", "info", dir.file("missing.mcap")}).status, 2);
  EXPECT_EQ(run_for_stdout({kNaoloop, "replay", text, "--domain", "156"}).status, 2);
  EXPECT_EQ(run_for_stdout({kNaoloop, "record", "-o", dir.file("x.mcap"), "--topics", "no_such_topic",
                            "--domain", "156"})
                .status,
            2);
  EXPECT_FALSE(test::fs::exists(dir.file("x.mcap")));
  write_source_recording(dir.file("ok.mcap"), 4);
  EXPECT_EQ(run_for_stdout({kNaoloop, "bag", "export", dir.file("ok.mcap"), "--topic", "calibration_offsets",
                            "--csv", dir.file("o.csv")})
                .status,
            2);
}

}  // namespace
}  // namespace naoloop
