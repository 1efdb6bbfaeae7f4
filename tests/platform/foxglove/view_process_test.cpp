// `naoloop view` and `naoloop record --foxglove` as processes on loopback (domains 225-229),
// checked by an independent Node.js client on Foxglove's own libraries (js/check_view.mjs,
// js/check_native_mcap.mjs): what the test publishes is what a Foxglove client decodes, raw and
// native; hostile clients are answered with status errors and counted; the client limit holds; a
// client that never reads loses its oldest messages while another keeps receiving; a WebSocket
// client that does not speak the protocol is refused; a recording with native channels reads in
// @mcap/core. Without node or its npm packages the Node checks report themselves skipped.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "platform/dds/messages.h"
#include "platform/dds/participant.h"
#include "platform/util/child_process.h"
#include "support/process_helpers.h"
#include "view_samples.h"

namespace naoloop {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using nlohmann::json;
using util::ChildProcess;

const std::string kNaoloop = std::string(NAOLOOP_BIN_DIR) + "/naoloop";

std::optional<std::string> node_path() {
  for (const char* dir : {"/usr/bin", "/usr/local/bin"}) {
    const std::string candidate = std::string(dir) + "/node";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

// Why the Node client cannot run here (empty if it can).
std::string node_client_missing() {
  if (!node_path()) return "no `node` (deploy/setup.sh installs Debian's nodejs)";
  const fs::path modules = fs::path(NAOLOOP_FOXGLOVE_JS_DIR) / "node_modules";
  for (const char* package : {"@foxglove/ws-protocol", "ws", "@foxglove/omgidl-serialization",
                              "@foxglove/omgidl-parser", "@mcap/core", "fzstd"}) {
    if (!fs::exists(modules / package / "package.json")) {
      return std::string("npm package ") + package + " missing in " + modules.string() +
             " (deploy/setup.sh runs `npm ci` there)";
    }
  }
  return {};
}

#define SKIP_WITHOUT_NODE_CLIENT()                     \
  do {                                                 \
    const std::string missing = node_client_missing(); \
    if (!missing.empty()) GTEST_SKIP() << missing;     \
  } while (0)

// Runs a Node script of js/ to its end (bounded: the script bounds its own waits) and parses its JSON.
json run_node(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {*node_path()};
  argv.push_back(std::string(NAOLOOP_FOXGLOVE_JS_DIR) + "/" + args.front());
  argv.insert(argv.end(), args.begin() + 1, args.end());
  const auto [status, out] = test::run_command(argv, 90s, test::Stderr::kInherited);
  EXPECT_EQ(status, 0) << out;
  const json parsed = json::parse(out, nullptr, false);
  return parsed.is_discarded() ? json{{"ok", false}, {"output", out}} : parsed;
}

dds::DdsOptions on_domain(int domain) {
  dds::DdsOptions options;
  options.domain_id = domain;
  options.profile = "loopback";
  return options;
}

// Publishes the samples of view_samples.h from this process every `period` until destroyed.
class SamplePublisher {
 public:
  SamplePublisher(int domain, unsigned width_px, unsigned height_px, std::chrono::milliseconds period)
      : participant_(on_domain(domain), "foxglove-test-publisher"),
        joints_(participant_, dds::topics::kJointState),
        images_(participant_, dds::topics::kCameraImage),
        detections_(participant_, dds::topics::kMarkerDetection),
        team_(participant_, dds::topics::kTeamState),
        decisions_(participant_, dds::topics::kTeamDecision),
        status_(participant_, dds::topics::kCalibrationStatus) {
    thread_ = std::thread([=] {
      for (int i = 0; !stop_; ++i) {
        joints_.write(test::view_joint_state(i));
        images_.write(test::view_camera_image(i, width_px, height_px));
        detections_.write(test::view_marker_detection(i));
        team_.write(test::view_team_state("nao-3", 2, 0.5, 1.0, i));
        team_.write(test::view_team_state("nao-4", 1, -4.0, 0.0, i));
        decisions_.write(test::view_team_decision(i));
        status_.write(test::view_calibration_status(i));
        std::this_thread::sleep_for(period);
      }
    });
  }
  ~SamplePublisher() {
    stop_ = true;
    thread_.join();
  }

 private:
  dds::Participant participant_;
  dds::JointStateWriter joints_;
  dds::CameraImageWriter images_;
  dds::MarkerDetectionWriter detections_;
  dds::TeamStateWriter team_;
  dds::TeamDecisionWriter decisions_;
  dds::CalibrationStatusWriter status_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// A `naoloop view --port 0` child; its URL from the line it prints when listening.
class ViewProcess {
 public:
  ViewProcess(int domain, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> argv = {kNaoloop, "view", "--port", "0", "--domain", std::to_string(domain)};
    argv.insert(argv.end(), extra.begin(), extra.end());
    process_ = std::make_unique<ChildProcess>(argv);
    const auto line = process_->read_line(20s);
    const json listening = json::parse(line.value_or(""), nullptr, false);
    if (!listening.is_discarded() && listening.value("event", "") == "listening") {
      url_ = "ws://127.0.0.1:" + std::to_string(listening["port"].get<int>());
    }
  }
  const std::string& url() const { return url_; }
  // Ctrl-C, then the "stopped" line with what it served.
  json stop() {
    EXPECT_EQ(process_->stop(SIGINT, 10s), 0);
    const auto line = process_->read_line(5s);
    const json stopped = json::parse(line.value_or(""), nullptr, false);
    return stopped.is_discarded() ? json::object() : stopped;
  }

 private:
  std::unique_ptr<ChildProcess> process_;
  std::string url_;
};

TEST(NaoloopView, ListeningLineNamesTheKernelsPort) {
  ViewProcess view(225);
  ASSERT_FALSE(view.url().empty());
  EXPECT_EQ(view.url().rfind("ws://127.0.0.1:", 0), 0u);
  EXPECT_NE(view.url(), "ws://127.0.0.1:0");
  EXPECT_EQ(view.stop()["event"], "stopped");
}

TEST(NaoloopView, FoxgloveClientDecodesJointsImagesCornersAndTheField) {
  SKIP_WITHOUT_NODE_CLIENT();
  SamplePublisher publisher(225, 64, 48, 20ms);
  ViewProcess view(225);
  ASSERT_FALSE(view.url().empty());
  const json r = run_node({"check_view.mjs", "decode", view.url(), "nao-3"});
  ASSERT_TRUE(r.value("ok", false)) << r.dump(2);
  std::map<std::string, json> channels;
  for (const auto& c : r["channels"]) channels[c["topic"]] = c;
  EXPECT_EQ(channels["naoloop/joint_state"]["encoding"], "cdr");
  EXPECT_EQ(channels["naoloop/joint_state"]["schemaEncoding"], "omgidl");
  EXPECT_EQ(channels["naoloop/joint_state"]["schemaName"], "naoloop::msg::JointState");
  EXPECT_EQ(channels["foxglove/camera/nao-3/top/image"]["schemaName"], "foxglove.RawImage");
  EXPECT_EQ(channels["foxglove/camera/nao-3/top/image"]["encoding"], "json");
  EXPECT_EQ(channels["foxglove/camera/nao-3/top/corners"]["schemaName"], "foxglove.ImageAnnotations");
  EXPECT_EQ(channels["foxglove/field"]["schemaName"], "foxglove.SceneUpdate");
  const json& d = r["decoded"];
  const auto expected_joints = test::view_joint_state(0);
  ASSERT_EQ(d["joint_state"]["position_rad"].size(), 25u);
  for (int k = 0; k < 25; ++k)
    EXPECT_EQ(d["joint_state"]["position_rad"][k].get<double>(), expected_joints.position_rad()[k]);
  EXPECT_EQ(d["camera_image"]["width_px"], 64);
  EXPECT_EQ(d["camera_image"]["data_bytes"], 64 * 48 * 2);
  EXPECT_EQ(d["image"]["encoding"], "yuyv");
  EXPECT_EQ(d["image"]["step"], 128);
  EXPECT_EQ(d["image"]["data_bytes"], 64 * 48 * 2);
  EXPECT_EQ(d["image"]["frame_id"], "nao-3/top_camera");
  ASSERT_EQ(d["corners"]["points"].size(), 4u);
  EXPECT_EQ(d["corners"]["points"][3]["x"], 40.5);
  EXPECT_EQ(d["corners"]["points"][3]["y"], 35.25);
  std::map<std::string, json> entities;
  for (const auto& e : d["field"]["entities"]) entities[e["id"]] = e;
  ASSERT_EQ(entities.count("robot/nao-3"), 1u) << d["field"].dump();
  EXPECT_EQ(entities["robot/nao-3"]["texts"][0], "nao-3 #2 Leader");
  EXPECT_EQ(entities["robot/nao-3"]["frame_id"], "field");
  EXPECT_EQ(entities.count("field"), 1u);
  EXPECT_EQ(d["progress"]["samples_done"], 3);
  EXPECT_EQ(d["progress"]["progress"], 0.25);
  const json stopped = view.stop();
  EXPECT_GT(stopped["topics"]["naoloop/joint_state"]["received"].get<int>(), 0) << stopped.dump();
}

TEST(NaoloopView, HostileClientMessagesAreAnsweredWithErrorsAndCounted) {
  SKIP_WITHOUT_NODE_CLIENT();
  SamplePublisher publisher(226, 64, 48, 20ms);
  ViewProcess view(226);
  ASSERT_FALSE(view.url().empty());
  const json r = run_node({"check_view.mjs", "hostile", view.url()});
  ASSERT_TRUE(r.value("ok", false)) << r.dump(2);
  ASSERT_EQ(r["statuses"].size(), 5u) << r.dump(2);
  for (const auto& s : r["statuses"]) EXPECT_EQ(s["level"], 2) << s.dump();
  EXPECT_NE(r["statuses"][0]["message"].get<std::string>().find("not JSON"), std::string::npos);
  EXPECT_NE(r["statuses"][1]["message"].get<std::string>().find("unknown op"), std::string::npos);
  EXPECT_NE(r["statuses"][2]["message"].get<std::string>().find("read-only"), std::string::npos);
  EXPECT_NE(r["statuses"][3]["message"].get<std::string>().find("read-only"), std::string::npos);
  EXPECT_NE(r["statuses"][4]["message"].get<std::string>().find("no channel 99999"), std::string::npos);
  const json stopped = view.stop();
  EXPECT_EQ(stopped["malformed_messages"], 3);  // not JSON, unknown op, no such channel
  EXPECT_EQ(stopped["refused_requests"], 2);    // a client advertise, a binary publish
}

TEST(NaoloopView, HandshakeWithoutTheSubprotocolIsRefusedWithHttp400) {
  SKIP_WITHOUT_NODE_CLIENT();
  ViewProcess view(227);
  ASSERT_FALSE(view.url().empty());
  const json r = run_node({"check_view.mjs", "plain", view.url()});
  ASSERT_TRUE(r.value("ok", false)) << r.dump(2);
  EXPECT_NE(r["body"].get<std::string>().find("foxglove.websocket.v1"), std::string::npos) << r.dump();
  EXPECT_EQ(view.stop()["clients_accepted"], 0);
}

TEST(NaoloopView, ClientOverTheLimitIsToldAndClosed) {
  SKIP_WITHOUT_NODE_CLIENT();
  ViewProcess view(227, {"--max-clients", "2"});
  ASSERT_FALSE(view.url().empty());
  const json r = run_node({"check_view.mjs", "limit", view.url(), "2"});
  ASSERT_TRUE(r.value("ok", false)) << r.dump(2);
  EXPECT_EQ(r["admitted"], 2);
  EXPECT_EQ(r["extra_status"]["level"], 2);
  EXPECT_NE(r["extra_status"]["message"].get<std::string>().find("too many clients"), std::string::npos);
  EXPECT_EQ(r["extra_close_code"], 1013);
  EXPECT_EQ(view.stop()["clients_refused"], 1);
}

TEST(NaoloopView, ClientThatNeverReadsLosesItsOldestWhileAnotherKeepsReceiving) {
  SKIP_WITHOUT_NODE_CLIENT();
  // 640x480 YUYV at 30 Hz: 60 images are 37 MB, far more than the socket buffers and the stalled
  // client's 1 MB queue hold, so it must lose messages; the reading client must get all 60.
  SamplePublisher publisher(228, 640, 480, 33ms);
  ViewProcess view(228, {"--client-queue-mb", "1", "--no-native"});
  ASSERT_FALSE(view.url().empty());
  const json r = run_node({"check_view.mjs", "slow", view.url(), "60"});
  ASSERT_TRUE(r.value("ok", false)) << r.dump(2);
  EXPECT_EQ(r["received"], 60);
  const json stopped = view.stop();
  EXPECT_GT(stopped["dropped_messages"].get<int>(), 0) << stopped.dump();
}

TEST(NaoloopView, BadArgumentsExitTwoNamingThem) {
  std::string out;
  EXPECT_EQ(test::run({kNaoloop, "view", "--bind", "not-an-address", "--port", "0", "--domain", "229"}, &out),
            2);
  EXPECT_NE(out.find("--bind"), std::string::npos) << out;
  EXPECT_EQ(test::run({kNaoloop, "view", "--topics", "naoloop/no_such_*", "--domain", "229"}, &out), 2);
  EXPECT_NE(out.find("no_such"), std::string::npos) << out;
  EXPECT_EQ(test::run({kNaoloop, "view", "--port", "70000"}, &out), 2);
  EXPECT_EQ(test::run({kNaoloop, "view", "--help"}, &out), 0);
  EXPECT_NE(out.find("--max-clients"), std::string::npos);
}

TEST(NaoloopRecord, FoxgloveRecordingOpensWithImagesAndTheField) {
  SKIP_WITHOUT_NODE_CLIENT();
  const fs::path dir = test::fresh_dir("foxglove-record");
  const std::string file = (dir / "view.mcap").string();
  {
    ChildProcess record({kNaoloop, "record", "-o", file, "--foxglove", "--domain", "229"});
    ASSERT_TRUE(record.read_line(20s).has_value());  // "recording N topics to FILE"
    {
      SamplePublisher publisher(229, 64, 48, 20ms);
      std::this_thread::sleep_for(1500ms);
    }
    EXPECT_EQ(record.stop(SIGINT, 10s), 0);
  }
  const json r = run_node({"check_native_mcap.mjs", file});
  ASSERT_TRUE(r.value("ok", false)) << r.dump(2);
  const json& c = r["channels"];
  const json& image = c["foxglove/camera/nao-3/top/image"];
  EXPECT_EQ(image["message_encoding"], "json");
  EXPECT_EQ(image["schema_name"], "foxglove.RawImage");
  EXPECT_EQ(image["schema_encoding"], "jsonschema");
  EXPECT_GT(image["count"].get<int>(), 0);
  EXPECT_EQ(image["first"]["encoding"], "yuyv");
  EXPECT_EQ(image["first"]["data"]["base64_bytes"], 64 * 48 * 2);
  EXPECT_EQ(c["foxglove/camera/nao-3/top/corners"]["schema_name"], "foxglove.ImageAnnotations");
  EXPECT_EQ(c["foxglove/field"]["schema_name"], "foxglove.SceneUpdate");
  EXPECT_EQ(c["foxglove/calibration/progress"]["first"]["samples_total"], 12);
  EXPECT_EQ(c["naoloop/joint_state"]["schema_encoding"], "omgidl");
  EXPECT_EQ(c["naoloop/joint_state"]["first"]["robot_id"], "nao-3");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace naoloop
