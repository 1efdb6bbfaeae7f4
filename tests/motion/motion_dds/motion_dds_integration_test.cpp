// The motion loop's DDS tools with real processes on the loopback profile, DDS domains 180-184:
// `naoloop push` into a lockstep physics robot (ground truth from the sensing service's --truth-out
// file, compared with a run without the push), the sim backend's refusal, `naoloop-stability
// --controller` for every listed controller, `naoloop demo-walk --record` and `naoloop bag plot`.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <future>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "motion/motion_dds/sensor_frames.h"
#include "motion/stability/balance_controller.h"
#include "platform/dds/messages.h"
#include "platform/util/child_process.h"
#include "support/process_helpers.h"

namespace naoloop {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using test::read_json;
using test::read_text;
using test::run;
using util::ChildProcess;

const std::string kBin = NAOLOOP_BIN_DIR;

fs::path fresh_dir(const std::string& name) { return test::fresh_dir("motion-dds-" + name); }

struct RobotRun {
  int sensing_code = -1;
  std::string sensing_output;
  int push_code = -1;
  std::string push_output;
  nlohmann::json truth;
};

// A lockstep physics robot standing for `seconds`, answered by naoloop-stability; with `push`, the
// arguments of a `naoloop push` started before the robot (it waits for the robot's push reader).
RobotRun run_robot(const std::string& domain, const fs::path& dir, const std::vector<std::string>& push) {
  RobotRun r;
  ChildProcess stability({kBin + "/naoloop-stability", "--robot", "nao-8", "--domain", domain}, false, true);
  std::future<void> pusher;
  if (!push.empty()) {
    std::vector<std::string> argv = {kBin + "/naoloop", "push", "--robot",  "nao-8",
                                     "--domain",        domain, "--wait-s", "30"};
    argv.insert(argv.end(), push.begin(), push.end());
    pusher = std::async(std::launch::async, [&r, argv] { r.push_code = run(argv, &r.push_output); });
  }
  r.sensing_code = run(
      {kBin + "/naoloop-sensing", "--robot", "nao-8", "--backend", "physics", "--clock", "lockstep", "--seed",
       "3", "--duration-s", "4", "--truth-out", (dir / "truth.json").string(), "--domain", domain},
      &r.sensing_output);
  if (pusher.valid()) pusher.wait();
  r.truth = read_json(dir / "truth.json");
  return r;
}

TEST(Push, OverDdsItTopplesALockstepRobotAtTheNamedCycleAndNotBefore) {
  const fs::path dir = fresh_dir("push");
  fs::create_directories(dir / "still");
  fs::create_directories(dir / "pushed");
  constexpr std::uint64_t kCycle = 200;  // 2.4 s at 83.3 Hz: the robot stood up within 1 s
  // The two runs at once, each on its own domain; lockstep makes them independent of the load.
  auto still = std::async(std::launch::async, [&] { return run_robot("180", dir / "still", {}); });
  const RobotRun pushed = run_robot(
      "181", dir / "pushed",
      {"--impulse-ns", "15", "--direction", "front", "--start-cycle", std::to_string(kCycle), "--json"});
  const RobotRun baseline = still.get();
  ASSERT_EQ(baseline.sensing_code, 0) << baseline.sensing_output;
  ASSERT_EQ(pushed.sensing_code, 0) << pushed.sensing_output;
  ASSERT_EQ(pushed.push_code, 0) << pushed.push_output;
  const auto reply =
      nlohmann::json::parse(pushed.push_output.substr(pushed.push_output.find('{')), nullptr, false);
  ASSERT_TRUE(reply.is_object()) << pushed.push_output;
  EXPECT_TRUE(reply["delivered"].get<bool>());
  EXPECT_EQ(reply["start_cycle"].get<std::uint64_t>(), kCycle);
  EXPECT_DOUBLE_EQ(reply["force_n"][0].get<double>(), -150.0);  // from the front: towards -x
  EXPECT_NE(pushed.sensing_output.find("cycle " + std::to_string(kCycle) + ": push 1 applied"),
            std::string::npos)
      << pushed.sensing_output;

  ASSERT_TRUE(baseline.truth.is_object());
  ASSERT_TRUE(pushed.truth.is_object());
  EXPECT_FALSE(baseline.truth["fell"].get<bool>()) << "the robot fell without a push";
  ASSERT_TRUE(pushed.truth["fell"].get<bool>()) << "a 15 N s push from the front did not topple the robot";
  const double cycle_s = pushed.truth["cycle_s"].get<double>();
  EXPECT_GT(pushed.truth["fall_time_s"].get<double>(), kCycle * cycle_s);
  EXPECT_LT(pushed.truth["fall_time_s"].get<double>(), kCycle * cycle_s + 1.5);
  // Up to the push's cycle both runs are one run, bit for bit; the first sample after it differs,
  // and the torso pitches backwards (negative pitch: leaning back) by far more than standing does.
  const auto& a = baseline.truth["samples"];
  const auto& b = pushed.truth["samples"];
  ASSERT_EQ(a.size(), b.size());
  bool first_after = true;
  double min_pitch_rad = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto cycle = a[i]["cycle"].get<std::uint64_t>();
    ASSERT_EQ(cycle, b[i]["cycle"].get<std::uint64_t>());
    if (cycle <= kCycle) {
      EXPECT_EQ(a[i], b[i]) << "the runs differ at cycle " << cycle << ", before the push";
      continue;
    }
    if (first_after) {
      EXPECT_NE(a[i], b[i]) << "cycle " << cycle << " is the same with and without the push";
      first_after = false;
    }
    min_pitch_rad = std::min(min_pitch_rad, b[i]["pitch_rad"].get<double>());
  }
  EXPECT_FALSE(first_after) << "no sample after the push";
  EXPECT_LT(min_pitch_rad, -30.0 * M_PI / 180.0) << "the torso did not pitch backwards";
  fs::remove_all(dir);
}

TEST(Push, TheSimBackendRefusesAPushAndSaysWhyAndAnAbsentRobotIsNotFound) {
  const std::string domain = "182";
  const fs::path dir = fresh_dir("refuse");
  const std::string log = (dir / "sensing.log").string();
  ChildProcess sensing({"/bin/sh", "-c",
                        "exec '" + kBin +
                            "/naoloop-sensing' --robot nao-5 --image-rate-hz 0 --duration-s 30 "
                            "--config-dir '" +
                            (dir / "robot").string() + "' --domain " + domain + " 2> '" + log + "'"},
                       false);
  std::string output;
  ASSERT_EQ(run({kBin + "/naoloop", "push", "--robot", "nao-5", "--impulse-ns", "5", "--direction", "left",
                 "--duration-s", "0.2", "--json", "--wait-s", "30", "--domain", domain},
                &output),
            0)
      << output;
  const auto reply = nlohmann::json::parse(output.substr(output.find('{')), nullptr, false);
  ASSERT_TRUE(reply.is_object()) << output;
  EXPECT_TRUE(reply["delivered"].get<bool>());
  EXPECT_EQ(reply["force_n"], nlohmann::json::array({0.0, -25.0, 0.0}));  // from the left: towards -y
  EXPECT_EQ(reply["direction"], "left");
  std::string said;
  for (int i = 0; i < 100 && said.find("refused") == std::string::npos; ++i) {
    std::this_thread::sleep_for(50ms);
    said = read_text(log);
  }
  EXPECT_NE(said.find("push 1 refused: the sim backend"), std::string::npos) << said;
  // Another robot's reader is not the robot asked for: no such robot, exit 1, named.
  EXPECT_EQ(run({kBin + "/naoloop", "push", "--robot", "nao-6", "--impulse-ns", "5", "--direction", "back",
                 "--wait-s", "1", "--domain", domain},
                &output),
            1)
      << output;
  EXPECT_NE(output.find("nao-6"), std::string::npos) << output;
  EXPECT_EQ(sensing.stop(SIGINT, 5000ms), 0);
  // Bad input: exit 2 naming the flag (the values themselves: push_command_test.cpp).
  EXPECT_EQ(
      run({kBin + "/naoloop", "push", "--robot", "nao-5", "--impulse-ns", "5", "--direction", "up"}, &output),
      2)
      << output;
  EXPECT_NE(output.find("--direction"), std::string::npos) << output;
  fs::remove_all(dir);
}

// Publishes sensor frames for the robots until each has answered with a stability state.
std::map<std::string, std::string> controllers_answering(const std::string& domain,
                                                         const std::vector<std::string>& robots) {
  dds::Participant participant(dds::DdsOptions{std::stoi(domain), "loopback"}, "motion-dds-test");
  std::mutex mutex;
  std::map<std::string, std::string> controller_of;
  dds::StabilityStateReader reader(participant, dds::topics::kStabilityState,
                                   [&](const msg::StabilityState& m, const auto&) {
                                     std::lock_guard<std::mutex> lock(mutex);
                                     controller_of[m.robot_id()] = m.controller();
                                   });
  dds::JointStateWriter joints(participant, dds::topics::kJointState);
  dds::InertialStateWriter inertial(participant, dds::topics::kInertialState);
  dds::FootPressureWriter feet(participant, dds::topics::kFootPressure);
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  for (std::uint64_t seq = 1; std::chrono::steady_clock::now() < deadline; ++seq) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (controller_of.size() >= robots.size()) break;
    }
    for (const auto& robot : robots) motion_test::write_sensor_frame(joints, inertial, feet, robot, seq);
    std::this_thread::sleep_for(20ms);
  }
  std::lock_guard<std::mutex> lock(mutex);
  return controller_of;
}

TEST(StabilityService, EveryListedControllerByFlagOrConfigFileReachesTheStabilityState) {
  const std::string domain = "183";
  const fs::path dir = fresh_dir("controllers");
  const auto names = stability::balance_controller_names();
  ASSERT_FALSE(names.empty());
  // The service's default is torso_p: the file names another one, so reading it shows.
  std::string from_file = names.front();
  for (const auto& n : names) {
    if (n != "torso_p") {
      from_file = n;
      break;
    }
  }
  const std::string config = (dir / "stability.yaml").string();
  std::ofstream(config) << "controller: " << from_file << "\n";
  std::map<std::string, std::string> expected;
  std::vector<std::unique_ptr<ChildProcess>> services;
  auto start = [&](const std::string& robot, std::vector<std::string> args, const std::string& controller) {
    std::vector<std::string> argv = {kBin + "/naoloop-stability", "--robot", robot, "--domain", domain};
    argv.insert(argv.end(), args.begin(), args.end());
    services.push_back(std::make_unique<ChildProcess>(argv, false, true));
    expected[robot] = controller;
  };
  for (const auto& name : names) start("flag-" + name, {"--controller", name}, name);
  start("file", {"--config", config}, from_file);
  start("flag-wins", {"--config", config, "--controller", names.back()}, names.back());
  std::vector<std::string> robots;
  for (const auto& [robot, controller] : expected) robots.push_back(robot);
  const auto answered = controllers_answering(domain, robots);
  for (const auto& [robot, controller] : expected) {
    const auto it = answered.find(robot);
    ASSERT_NE(it, answered.end()) << robot << " never answered";
    EXPECT_EQ(it->second, controller) << robot;
  }
  for (auto& s : services) EXPECT_EQ(s->stop(SIGTERM, 5000ms), 0);

  // An unknown name, on the command line or in the file: exit 2, naming where and every known name.
  std::ofstream(dir / "bad.yaml") << "controller: magic\n";
  for (const auto& argv : std::vector<std::vector<std::string>>{
           {kBin + "/naoloop-stability", "--robot", "x", "--controller", "magic"},
           {kBin + "/naoloop-stability", "--robot", "x", "--config", (dir / "bad.yaml").string()}}) {
    std::string output;
    EXPECT_EQ(run(argv, &output), 2) << output;
    EXPECT_NE(output.find(argv[4] == "magic" ? "--controller" : (dir / "bad.yaml").string()),
              std::string::npos)
        << output;
    for (const auto& name : names) EXPECT_NE(output.find(name), std::string::npos) << name << ": " << output;
  }
  fs::remove_all(dir);
}

TEST(DemoWalk, ItsRecordingHoldsTheLoopAndBagPlotDrawsTheTorsoPitchFromIt) {
  const std::string domain = "184";
  const fs::path dir = fresh_dir("record");
  const std::string mcap = (dir / "run.mcap").string();
  std::string output;
  ASSERT_EQ(run({kBin + "/naoloop",
                 "demo-walk",
                 "--clock",
                 "lockstep",
                 "--seconds",
                 "4",
                 "--stand-s",
                 "1",
                 "--in-place-s",
                 "1",
                 "--speed-mps",
                 "0.1",
                 "--seed",
                 "5",
                 "--raw-seconds",
                 "0",
                 "--record",
                 mcap,
                 "--push-at-s",
                 "3",
                 "--push-impulse-ns",
                 "2",
                 "--push-direction",
                 "back",
                 "--json",
                 (dir / "result.json").string(),
                 "--work-dir",
                 (dir / "work").string(),
                 "--domain",
                 domain},
                &output),
            0)
      << output;
  const auto result = read_json(dir / "result.json");
  ASSERT_TRUE(result.is_object()) << output;
  EXPECT_TRUE(result["push"]["sent"].get<bool>());
  EXPECT_EQ(result["push"]["start_cycle"].get<int>(), 250);

  ASSERT_EQ(run({kBin + "/naoloop", "bag", "info", mcap, "--json"}, &output), 0) << output;
  const auto info = nlohmann::json::parse(output, nullptr, false);
  ASSERT_TRUE(info.is_object()) << output;
  std::map<std::string, std::uint64_t> count;
  for (const auto& t : info["topics"])
    count[t["topic"].get<std::string>()] = t["message_count"].get<std::uint64_t>();
  EXPECT_GT(count["naoloop/joint_command"], 200u) << output;
  EXPECT_GT(count["naoloop/stability_state"], 200u) << output;
  EXPECT_GT(count["naoloop/inertial_state"], 200u) << output;
  EXPECT_EQ(count["naoloop/push_command"], 1u) << output;

  const std::string png = (dir / "pitch.png").string();
  ASSERT_EQ(run({kBin + "/naoloop", "bag", "plot", mcap, "--topic", "inertial_state", "--field",
                 "torso_pitch_rad", "--field", "torso_roll_rad", "--robot", "nao-1", "--out", png},
                &output),
            0)
      << output;
  const std::string bytes = read_text(png);
  ASSERT_GT(bytes.size(), 2000u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  EXPECT_NE(output.find("series"), std::string::npos) << output;
  ASSERT_EQ(run({kBin + "/naoloop", "bag", "plot", mcap, "--topic", "naoloop/joint_command", "--field",
                 "position_rad[3]", "--field", "stiffness.LHipPitch", "--x", "cycle", "--out",
                 (dir / "joints.png").string()},
                &output),
            0)
      << output;
  EXPECT_TRUE(fs::file_size(dir / "joints.png") > 2000);

  // Errors: exit 2, naming what is wrong.
  const std::string text_file = (dir / "not.mcap").string();
  std::ofstream(text_file) << "not MCAP\n";
  const std::string out = (dir / "x.png").string();
  struct Case {
    std::vector<std::string> args;
    std::vector<std::string> mentions;
  };
  const std::vector<Case> cases = {
      {{mcap, "--topic", "no_such_topic", "--field", "x", "--out", out},
       {"no_such_topic", "naoloop/joint_command"}},
      {{mcap, "--topic", "inertial_state", "--field", "torso_pich_rad", "--out", out},
       {"torso_pich_rad", "torso_pitch_rad"}},
      {{mcap, "--topic", "inertial_state", "--field", "robot_id", "--out", out}, {"robot_id", "not numeric"}},
      {{mcap, "--topic", "inertial_state", "--field", "torso_pitch_rad", "--robot", "nao-99", "--out", out},
       {"nao-99", "nao-1"}},
      {{mcap, "--topic", "inertial_state", "--field", "gyro_rad_s[", "--out", out}, {"--field"}},
      {{mcap, "--topic", "inertial_state", "--field", "torso_pitch_rad", "--x", "frames", "--out", out},
       {"--x"}},
      {{mcap, "--topic", "inertial_state", "--out", out}, {"--field"}},
      {{text_file, "--topic", "inertial_state", "--field", "torso_pitch_rad", "--out", out}, {text_file}},
      {{(dir / "missing.mcap").string(), "--topic", "inertial_state", "--field", "x", "--out", out},
       {"missing.mcap"}},
  };
  // Each a process of its own, run side by side (a process start is most of each case's time).
  std::vector<std::future<std::pair<int, std::string>>> results;
  for (const auto& c : cases) {
    std::vector<std::string> argv = {kBin + "/naoloop", "bag", "plot"};
    argv.insert(argv.end(), c.args.begin(), c.args.end());
    results.push_back(std::async(std::launch::async, [argv] {
      std::string text;
      const int code = run(argv, &text);
      return std::make_pair(code, text);
    }));
  }
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto [code, text] = results[i].get();
    EXPECT_EQ(code, 2) << cases[i].args[2] << " " << cases[i].args[4] << "\n" << text;
    for (const auto& m : cases[i].mentions)
      EXPECT_NE(text.find(m), std::string::npos) << m << " in:\n" << text;
  }
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace naoloop
