// The motion loop with real processes over the loopback profile: naoloop-sensing (physics backend) and
// naoloop-stability, started by `naoloop demo-walk` or directly. Ground truth comes from the sensing
// service's --truth-out file (the test rig's), timing from its --loop-stats-out file.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "platform/dds/messages.h"
#include "platform/robot/nao_joints.h"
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

fs::path fresh_dir(const std::string& name) { return test::fresh_dir("motion-" + name); }

// demo-walk: stand 10 s, walk in place 2 s, then forward; true torso x over the first 10 s and the
// distance at the end.
void expect_stands_then_walks_two_metres(const std::string& clock, const std::string& domain) {
  const fs::path dir = fresh_dir("walk-" + clock);
  std::string output;
  const int code = run({kBin + "/naoloop", "demo-walk",
                        "--clock",         clock,
                        "--seconds",       "30",
                        "--stand-s",       "10",
                        "--in-place-s",    "2",
                        "--speed-mps",     "0.2",
                        "--seed",          "4",
                        "--raw-seconds",   "1",
                        "--json",          (dir / "result.json").string(),
                        "--work-dir",      (dir / "work").string(),
                        "--plot",          (dir / "walk.png").string(),
                        "--domain",        domain},
                       &output);
  ASSERT_EQ(code, 0) << output;
  const auto result = read_json(dir / "result.json");
  ASSERT_FALSE(result.is_null()) << output;
  EXPECT_FALSE(result["fell"].get<bool>()) << output;
  EXPECT_GE(result["distance_m"].get<double>(), 2.0) << output;
  EXPECT_NEAR(result["seconds"].get<double>(), 30.0, 0.05);
  EXPECT_GT(result["model_mass_kg"].get<double>(), 5.0);
  EXPECT_LT(result["model_mass_kg"].get<double>(), 5.7);
  for (const char* key : {"p50", "p99", "max"}) EXPECT_GT(result["loop_latency_ms"][key].get<double>(), 0.0);
  EXPECT_GT(result["raw_dds_round_trip_ms"]["p50"].get<double>(), 0.0);
  EXPECT_GT(result["cycles"].get<int>(), 2400);
  EXPECT_GT(result["wall_s"].get<double>(), 0.0);
  // Standing: the torso stays where it is for the first 10 s.
  const auto truth = read_json(dir / "work" / "truth.json");
  ASSERT_FALSE(truth.is_null());
  const double x0 = truth["torso_start_m"][0].get<double>();
  const double z0 = truth["torso_start_m"][2].get<double>();
  for (const auto& s : truth["samples"]) {
    if (s["t_s"].get<double>() > 10.0) break;
    EXPECT_NEAR(s["x_m"].get<double>(), x0, 0.03) << "at " << s["t_s"] << " s";
    EXPECT_NEAR(s["z_m"].get<double>(), z0, 0.04) << "at " << s["t_s"] << " s";
    EXPECT_FALSE(s["fallen"].get<bool>());
  }
  EXPECT_TRUE(fs::file_size(dir / "walk.png") > 1000);
  fs::remove_all(dir);
}

TEST(MotionLoop, LockstepRobotStandsTenSecondsThenWalksTwoMetresWithoutFalling) {
  expect_stands_then_walks_two_metres("lockstep", "130");
}

TEST(MotionLoop, RealtimeRobotStandsTenSecondsThenWalksTwoMetresWithoutFalling) {
  expect_stands_then_walks_two_metres("realtime", "131");
}

TEST(MotionLoop, TwoLockstepRunsWithOneSeedAreIdentical) {
  const fs::path dir = fresh_dir("repeat");
  for (const char* run_name : {"a", "b"}) {
    std::string output;
    const int code = run({kBin + "/naoloop", "demo-walk",
                          "--clock",         "lockstep",
                          "--seconds",       "8",
                          "--stand-s",       "1",
                          "--in-place-s",    "2",
                          "--speed-mps",     "0.2",
                          "--seed",          "11",
                          "--raw-seconds",   "0",
                          "--work-dir",      (dir / run_name).string(),
                          "--record",        (dir / run_name / "run.mcap").string(),
                          "--domain",        "132"},
                         &output);
    ASSERT_EQ(code, 0) << output;
  }
  const std::string a = read_text(dir / "a" / "truth.json");
  const std::string b = read_text(dir / "b" / "truth.json");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b) << "the ground truth of two runs with seed 11 differs";
  // Another seed: other sensor noise, another run.
  std::string output;
  ASSERT_EQ(
      run({kBin + "/naoloop", "demo-walk", "--clock",       "lockstep", "--seconds",   "8",
           "--stand-s",       "1",         "--in-place-s",  "2",        "--speed-mps", "0.2",
           "--seed",          "12",        "--raw-seconds", "0",        "--work-dir",  (dir / "c").string(),
           "--domain",        "132"},
          &output),
      0)
      << output;
  EXPECT_NE(read_text(dir / "c" / "truth.json"), a);
  // The recording holds the motion loop's topics.
  ASSERT_EQ(run({kBin + "/naoloop", "bag", "info", (dir / "a" / "run.mcap").string()}, &output), 0) << output;
  for (const char* topic : {"naoloop/joint_command", "naoloop/foot_pressure", "naoloop/walk_request",
                            "naoloop/stability_state", "naoloop/joint_state", "naoloop/inertial_state"}) {
    EXPECT_NE(output.find(topic), std::string::npos) << topic << " not recorded:\n" << output;
  }
  fs::remove_all(dir);
}

// Joint state of one robot, collected from another process's point of view (this test's participant).
struct JointStateLog {
  std::mutex mutex;
  std::vector<std::pair<std::chrono::steady_clock::time_point, msg::JointState>> samples;
};

TEST(MotionLoop, ARobotWhoseCommandsStopHoldsThenLowersStiffnessToZero) {
  const std::string domain = "133";
  const fs::path dir = fresh_dir("stop");
  dds::Participant participant(dds::DdsOptions{std::stoi(domain), "loopback"}, "motion-loop-test");
  JointStateLog log;
  dds::JointStateReader reader(participant, dds::topics::kJointState,
                               [&](const msg::JointState& m, const auto&) {
                                 if (m.robot_id() != "nao-3") return;
                                 std::lock_guard<std::mutex> lock(log.mutex);
                                 log.samples.emplace_back(std::chrono::steady_clock::now(), m);
                               });
  ChildProcess stability({kBin + "/naoloop-stability", "--robot", "nao-3", "--domain", domain}, false, true);
  ChildProcess sensing(
      {kBin + "/naoloop-sensing", "--robot", "nao-3", "--backend", "physics", "--clock", "realtime",
       "--duration-s", "20", "--loop-stats-out", (dir / "stats.json").string(), "--domain", domain},
      false, true);
  // Wait until the robot follows commands for a while.
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  std::size_t following = 0;
  while (following < 250 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(50ms);
    std::lock_guard<std::mutex> lock(log.mutex);
    following = 0;
    for (const auto& [t, m] : log.samples) following += m.moving() ? 1 : 0;
  }
  ASSERT_GE(following, 250u) << "the robot never followed the stability service's commands";
  double stiffness_before = 0.0;
  {
    std::lock_guard<std::mutex> lock(log.mutex);
    for (double s : log.samples.back().second.stiffness()) stiffness_before = std::max(stiffness_before, s);
  }
  ASSERT_GT(stiffness_before, 0.3);
  stability.stop(SIGKILL);
  const auto killed = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(3500ms);
  std::vector<std::pair<double, double>> after;  // seconds after the kill, max stiffness over the joints
  std::vector<std::pair<double, double>> knee;   // seconds after the kill, the left knee's target
  {
    std::lock_guard<std::mutex> lock(log.mutex);
    for (const auto& [t, m] : log.samples) {
      if (t < killed) continue;
      double s = 0.0;
      for (double v : m.stiffness()) s = std::max(s, v);
      after.emplace_back(std::chrono::duration<double>(t - killed).count(), s);
      knee.emplace_back(after.back().first, m.commanded_rad()[robot::index(robot::Joint::kLKneePitch)]);
    }
  }
  ASSERT_GT(after.size(), 150u);
  // Hold 0.3 s, crouch over 1.0 s at that stiffness, then a ramp of 1.0 s to 0 (joint_safety.h); a
  // cycle or two of slack for delivery.
  for (std::size_t i = 1; i < after.size(); ++i) {
    EXPECT_LE(after[i].second, after[i - 1].second + 1e-9)
        << "stiffness rose again at " << after[i].first << " s";
  }
  for (const auto& [t, s] : after) {
    if (t < 1.2) {
      EXPECT_NEAR(s, stiffness_before, 0.05) << "held at " << t << " s";
    }
    if (t > 1.5 && t < 2.1) {
      EXPECT_LT(s, stiffness_before) << "lowering at " << t << " s";
      EXPECT_GT(s, 0.0) << "gradually, not at once, at " << t << " s";
    }
    if (t > 2.45) {
      EXPECT_EQ(s, 0.0) << "limp at " << t << " s";
    }
  }
  for (const auto& [t, q] : knee) {
    if (t > 1.45) {
      EXPECT_NEAR(q, 1.7 /* joint_safety.h crouch_pose_rad() */, 1e-6) << "crouched at " << t << " s";
    }
  }
  // The robot still publishes (the service did not stop with its controller).
  EXPECT_TRUE(sensing.running());
  EXPECT_EQ(sensing.stop(SIGTERM, 5000ms), 0);
  const auto stats = read_json(dir / "stats.json");
  ASSERT_FALSE(stats.is_null());
  EXPECT_GT(stats["missed_cycles"].get<int>(), 150);
  EXPECT_EQ(stats["watchdog"]["state_at_end"], "stiffness 0");
  fs::remove_all(dir);
}

TEST(MotionLoop, AStabilityServiceThatIsStoppedForASecondReportsTheFramesItMissed) {
  const std::string domain = "134";
  const fs::path dir = fresh_dir("starved");
  dds::Participant participant(dds::DdsOptions{std::stoi(domain), "loopback"}, "motion-loop-test");
  std::mutex mutex;
  std::uint64_t cycles_behind = 0;
  dds::StabilityStateReader reader(participant, dds::topics::kStabilityState,
                                   [&](const msg::StabilityState& m, const auto&) {
                                     std::lock_guard<std::mutex> lock(mutex);
                                     cycles_behind = std::max(cycles_behind, m.cycles_behind());
                                   });
  ChildProcess stability({kBin + "/naoloop-stability", "--robot", "nao-4", "--domain", domain}, false, true);
  ChildProcess sensing(
      {kBin + "/naoloop-sensing", "--robot", "nao-4", "--backend", "physics", "--clock", "realtime",
       "--duration-s", "12", "--loop-stats-out", (dir / "stats.json").string(), "--domain", domain},
      false, true);
  std::this_thread::sleep_for(7s);  // the duplicate check (about 2.5 s), then the loop runs
  std::uint64_t behind_before = 0;
  {
    std::lock_guard<std::mutex> lock(mutex);
    behind_before = cycles_behind;  // a loaded machine may already have skipped a frame or two
  }
  ASSERT_EQ(::kill(stability.pid(), SIGSTOP), 0);
  std::this_thread::sleep_for(1000ms);
  ASSERT_EQ(::kill(stability.pid(), SIGCONT), 0);
  ASSERT_TRUE(sensing.wait(30s).has_value());
  const auto stats = read_json(dir / "stats.json");
  ASSERT_FALSE(stats.is_null());
  // About 83 frames of the stopped second went unanswered, as the robot counts them.
  EXPECT_GE(stats["missed_cycles"].get<int>(), 60);
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_GE(cycles_behind, behind_before + 60) << "the stability service did not report the frames it missed";
  EXPECT_LE(cycles_behind, behind_before + 200);
  fs::remove_all(dir);
}

TEST(MotionLoop, UsageErrorsExitTwoAndNameTheFlag) {
  struct Case {
    std::vector<std::string> argv;
    std::string mentions;
  };
  const std::vector<Case> cases = {
      {{kBin + "/naoloop-sensing", "--robot", "nao-1", "--backend", "physics", "--rate-hz", "90"},
       "--rate-hz"},
      {{kBin + "/naoloop-sensing", "--robot", "nao-1", "--clock", "lockstep"}, "--clock"},
      {{kBin + "/naoloop-sensing", "--robot", "nao-1", "--backend", "physics", "--clock", "sometimes"},
       "--clock"},
      {{kBin + "/naoloop-stability"}, "--robot"},
      {{kBin + "/naoloop-stability", "--robot", "nao-1", "--controller", "magic"}, "--controller"},
      {{kBin + "/naoloop", "demo-walk", "--clock", "sometimes"}, "--clock"},
      {{kBin + "/naoloop", "demo-walk", "--seconds", "3", "--stand-s", "2", "--in-place-s", "2"},
       "--seconds"},
      {{kBin + "/naoloop", "bench-loop", "--seconds", "0"}, "--seconds"},
  };
  for (const auto& c : cases) {
    std::string output;
    std::string line;
    for (const auto& a : c.argv) line += a.substr(a.rfind('/') + 1) + " ";
    EXPECT_EQ(run(c.argv, &output), 2) << line << "\n" << output;
    EXPECT_NE(output.find(c.mentions), std::string::npos) << line << "\n" << output;
  }
}

}  // namespace
}  // namespace naoloop
