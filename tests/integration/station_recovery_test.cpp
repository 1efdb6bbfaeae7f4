// The station workflow under concurrency and crashes, with real processes on loopback DDS:
//   - two robots calibrated at the same time each receive only their own offsets;
//   - a robot that joins late receives its latest offsets;
//   - a robot whose sensing service is killed (SIGKILL) mid-session and restarted, and a station
//     front end killed mid-session and resumed, finish the session with the samples captured before
//     the crash (not taken again), and the robot's offsets file parses after every step;
//   - a robot whose command reader matched the station's writer only after the station's first
//     command (a volatile reader never receives that write) is sent the command again, and the
//     session completes.
// Each test uses eight poses of the dense set (config/calibration/poses_dense.yaml) to stay short.
// Eight poses leave standard deviations of up to ~0.8 deg, above the default acceptance limit of
// 0.5 deg, so the solver runs with a copy of the default settings whose only change is
// max_std_deg: 1.5. The accuracy itself is station_integration_test's subject, not this file's.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <thread>

#include "calibration/offsets/robot_offsets.h"
#include "platform/dds/messages.h"
#include "platform/dds/participant.h"
#include "platform/robot/nao_joints.h"
#include "platform/util/child_process.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using nlohmann::json;
using util::ChildProcess;
using Clock = std::chrono::steady_clock;

const std::string kBin = NAOLOOP_BIN_DIR;
const std::string kSource = NAOLOOP_SOURCE_DIR;
constexpr int kPoses = 8;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// A single-quoted shell word.
std::string quoted(const std::string& word) {
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Runs `argv` through `sh -c exec ...` so its stderr goes where `redirect` says ("2>FILE" or
// "2>&1"); exec keeps the pid, so signals reach the program itself.
std::unique_ptr<ChildProcess> start(const std::vector<std::string>& argv, const std::string& redirect,
                                    bool capture_stdout) {
  std::string command = "exec";
  for (const auto& a : argv) command += " " + quoted(a);
  command += " " + redirect;
  return std::make_unique<ChildProcess>(std::vector<std::string>{"/bin/sh", "-c", command}, capture_stdout);
}

// The parsed offsets file of a robot (nullopt if there is none yet). A file that exists but does
// not parse, or names another robot, fails the test.
std::optional<offsets::RobotOffsets> offsets_file(const fs::path& config_dir, const std::string& robot,
                                                  const std::string& step) {
  const fs::path path = config_dir / "offsets.yaml";
  if (!fs::exists(path)) return std::nullopt;
  try {
    offsets::RobotOffsets o = offsets::load_offsets(path.string());
    EXPECT_EQ(o.robot_id, robot) << step << ": " << path;
    return o;
  } catch (const std::exception& e) {
    ADD_FAILURE() << step << ": the offsets file " << path << " is broken: " << e.what() << "\n"
                  << read_text(path);
    return std::nullopt;
  }
}

// How often a progress log announced pose `index` (0-based): "[index+1/total] pose ...".
int pose_lines(const std::string& log, int index) {
  const std::string tag = "[" + std::to_string(index + 1) + "/" + std::to_string(kPoses) + "] pose";
  int n = 0;
  for (std::size_t at = log.find(tag); at != std::string::npos; at = log.find(tag, at + 1)) ++n;
  return n;
}

// The station front end (`naoloop calibrate`), its progress and result lines on one pipe.
class FrontEnd {
 public:
  explicit FrontEnd(const std::vector<std::string>& argv) : process_(start(argv, "2>&1", true)) {}

  // Reads lines until `done(line)` is true (returns true), the output ends or the time is up.
  bool read_until(const std::function<bool(const std::string&)>& done, std::chrono::seconds limit) {
    const auto deadline = Clock::now() + limit;
    while (Clock::now() < deadline) {
      auto line = process_->read_line(200ms);
      if (!line) {
        if (!process_->running()) return false;
        continue;
      }
      log_ += *line + "\n";
      if (line->rfind("    captured ", 0) == 0) ++captured_;
      if (done(*line)) return true;
    }
    return false;
  }
  // Reads to the end of the output; the exit status, or nullopt if it did not end in time.
  std::optional<int> finish(std::chrono::seconds limit) {
    read_until([](const std::string&) { return false; }, limit);
    return process_->wait(5000ms);
  }
  // Reads whatever is there without waiting for the end (for two front ends side by side).
  bool poll() {
    while (auto line = process_->read_line(50ms)) {
      log_ += *line + "\n";
      if (line->rfind("    captured ", 0) == 0) ++captured_;
    }
    return process_->running();
  }
  int kill9() { return process_->stop(SIGKILL, 5000ms); }
  std::optional<int> wait(std::chrono::milliseconds t) { return process_->wait(t); }

  const std::string& log() const { return log_; }
  int captured() const { return captured_; }
  int pose_lines(int index) const { return naoloop::pose_lines(log_, index); }
  int all_pose_lines() const {
    int n = 0;
    for (int i = 0; i < kPoses; ++i) n += pose_lines(i);
    return n;
  }

 private:
  std::unique_ptr<ChildProcess> process_;
  std::string log_;
  int captured_ = 0;
};

// One test's processes and files: a station directory, robots' config directories, the pose and
// settings files, logs. Every process is stopped when the rig goes; the files are kept when the
// test failed.
class Rig {
 public:
  Rig(const std::string& name, int domain) : domain_(std::to_string(domain)) {
    dir_ = fs::temp_directory_path() / ("naoloop-recovery-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "logs");
    // Eight poses of the dense set: the bottom camera at roll 15 and at pitch 18 deg, and six of
    // the top camera's.
    std::vector<std::string> dense;
    std::istringstream lines(read_text(kSource + "/config/calibration/poses_dense.yaml"));
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("  - {", 0) == 0) dense.push_back(line);
    }
    EXPECT_EQ(dense.size(), 18u) << "poses_dense.yaml changed; pick this test's poses again";
    std::string poses = "# eight poses of config/calibration/poses_dense.yaml\nposes:\n";
    for (int i : {4, 9, 12, 13, 14, 15, 16, 17}) poses += dense.at(static_cast<std::size_t>(i)) + "\n";
    std::ofstream(pose_file()) << poses;
    std::string settings = read_text(kSource + "/config/calibration/default.yaml");
    const std::regex limit("max_std_deg: *[0-9.]+");
    EXPECT_TRUE(std::regex_search(settings, limit)) << "default.yaml has no max_std_deg";
    std::ofstream(settings_file()) << std::regex_replace(settings, limit, "max_std_deg: 1.5");
  }
  ~Rig() {
    processes_.clear();  // SIGTERM, then SIGKILL
    if (!::testing::Test::HasFailure()) {
      fs::remove_all(dir_);
    } else {
      std::cout << "kept " << dir_ << " (logs in logs/)\n";
    }
  }

  const fs::path& dir() const { return dir_; }
  std::string pose_file() const { return (dir_ / "poses.yaml").string(); }
  std::string settings_file() const { return (dir_ / "settings.yaml").string(); }
  std::string station_dir() const { return (dir_ / "station").string(); }
  fs::path config_dir(const std::string& robot) const { return dir_ / "robots" / robot; }
  const std::string& domain() const { return domain_; }
  std::vector<std::string> with_dds(std::vector<std::string> argv) const {
    argv.insert(argv.end(), {"--domain", domain_});
    return argv;
  }

  // A process of the system, its stderr in logs/<log>.log (appended across restarts).
  ChildProcess& run(const std::string& key, const std::vector<std::string>& argv) {
    auto& slot = processes_[key];
    slot.reset();
    slot = start(with_dds(argv), "2>>" + quoted((dir_ / "logs" / (key + ".log")).string()), false);
    return *slot;
  }
  void stop(const std::string& key, int signal_number = SIGTERM) {
    auto it = processes_.find(key);
    if (it == processes_.end()) return;
    it->second->stop(signal_number);
    processes_.erase(it);
  }
  ChildProcess& sensing(const std::string& robot, int seed) {
    return run("sensing-" + robot,
               {kBin + "/naoloop-sensing", "--robot", robot, "--seed", std::to_string(seed), "--config-dir",
                config_dir(robot).string(), "--backlash-deg", "0"});
  }
  ChildProcess& detection(const std::string& robot) {
    return run("detection-" + robot, {kBin + "/naoloop-marker-detection", "--robot", robot});
  }
  ChildProcess& solver() {
    return run("solver", {kBin + "/naoloop-calibration-solver", "--station-dir", station_dir(),
                          "--station-id", "recovery-station", "--settings", settings_file()});
  }
  std::vector<std::string> calibrate(const std::string& robot, const std::string& json_out,
                                     bool resume = false) const {
    std::vector<std::string> argv = {
        kBin + "/naoloop", "calibrate",   "--robot", robot,    "--poses",      pose_file(),       "--apply",
        "--station-dir",   station_dir(), "--json",  json_out, "--station-id", "recovery-station"};
    if (resume) argv.push_back("--resume");
    return with_dds(argv);
  }
  // `naoloop offsets push FILE` into the station's archive; its output.
  std::string push(const std::string& file) const {
    ChildProcess p(with_dds({kBin + "/naoloop", "offsets", "push", file, "--archive",
                             station_dir() + "/offsets", "--station", "recovery-station",
                             // discovery alone takes up to 2 s with both cores loaded; the push
                             // returns as soon as a reader acknowledged
                             "--wait-s", "10"}));
    std::string out;
    while (auto line = p.read_line(15000ms)) out += *line + "\n";
    const auto status = p.wait(5000ms);
    EXPECT_TRUE(status && *status == 0) << "offsets push " << file << " failed:\n" << out;
    return out;
  }

  // The stored samples of a robot's session: pose index -> capture stamp (wire/<index>.json).
  std::map<int, std::uint64_t> stored_samples(const std::string& robot,
                                              std::string* session = nullptr) const {
    std::map<int, std::uint64_t> out;
    const fs::path sessions = fs::path(station_dir()) / "sessions" / robot;
    if (!fs::is_directory(sessions)) return out;
    std::vector<fs::path> dirs;
    for (const auto& e : fs::directory_iterator(sessions)) dirs.push_back(e.path());
    if (dirs.size() != 1) {
      ADD_FAILURE() << "expected one session of " << robot << ", found " << dirs.size();
      return out;
    }
    if (session != nullptr) *session = dirs[0].filename().string();
    for (const auto& e : fs::directory_iterator(dirs[0] / "wire")) {
      if (e.path().extension() != ".json") continue;  // a write in progress: .NNNN.json.XXXXXX
      const json j = json::parse(read_text(e.path()));
      out[j.at("sample_index").get<int>()] = j.at("stamp_ns").get<std::uint64_t>();
    }
    return out;
  }

 private:
  std::string domain_;
  fs::path dir_;
  std::map<std::string, std::unique_ptr<ChildProcess>> processes_;
};

// One joint sample of `robot` whose offsets version is `version`, via `naoloop echo` (bounded).
std::optional<json> joint_sample_with_version(const Rig& rig, const std::string& robot, std::uint32_t version,
                                              std::chrono::seconds limit = 30s) {
  const auto deadline = Clock::now() + limit;
  while (Clock::now() < deadline) {
    ChildProcess echo(rig.with_dds({kBin + "/naoloop", "echo", "joint_state", "--robot", robot, "--count",
                                    "1", "--timeout-s", "5"}),
                      true, true);
    if (auto line = echo.read_line(8000ms)) {
      json sample = json::parse(*line);
      if (sample["offsets_version"] == version) return sample;
    }
    std::this_thread::sleep_for(200ms);
  }
  return std::nullopt;
}

// The offsets a robot applies to one joint, as its readings show them.
double applied_rad(const json& sample, const std::string& joint) {
  return sample["position_rad"][joint].get<double>() - sample["raw_position_rad"][joint].get<double>();
}

// The stored offsets equal a solver result (the `result` object of `naoloop calibrate --json`).
void expect_same_offsets(const offsets::RobotOffsets& stored, const json& result, const std::string& what) {
  EXPECT_EQ(stored.robot_id, result["robot_id"].get<std::string>()) << what;
  EXPECT_EQ(stored.version, result["version"].get<std::uint32_t>()) << what;
  EXPECT_EQ(stored.session_id, result["session_id"].get<std::string>()) << what;
  EXPECT_EQ(stored.station_id, "recovery-station") << what;
  for (std::size_t i = 0; i < robot::kNumJoints; ++i) {
    const std::string name(robot::kJointNames[i]);
    EXPECT_NEAR(stored.joint_offset_rad[i], result["joint_offset_rad"][name].get<double>(), 1e-12)
        << what << " " << name;
  }
  ASSERT_EQ(stored.parameters.size(), result["parameters"].size()) << what;
  for (std::size_t p = 0; p < stored.parameters.size(); ++p) {
    EXPECT_EQ(stored.parameters[p].name, result["parameters"][p]["name"].get<std::string>()) << what;
    EXPECT_NEAR(stored.parameters[p].value_rad, result["parameters"][p]["value_rad"].get<double>(), 1e-12)
        << what << " " << stored.parameters[p].name;
  }
}

// The largest difference between the parameter values of a stored file and a result.
double largest_difference_rad(const offsets::RobotOffsets& stored, const json& result) {
  double largest = 0.0;
  for (std::size_t p = 0; p < stored.parameters.size() && p < result["parameters"].size(); ++p) {
    largest = std::max(largest, std::abs(stored.parameters[p].value_rad -
                                         result["parameters"][p]["value_rad"].get<double>()));
  }
  return largest;
}

offsets::RobotOffsets pushed_offsets(const std::string& robot, double lhiproll_deg) {
  offsets::RobotOffsets o;
  o.robot_id = robot;
  o.version = 1;  // push numbers it as the robot's next version
  o.station_id = "recovery-station";
  o.session_id = "pushed";
  o.joint_offset_rad[robot::index(robot::Joint::kLHipRoll)] = lhiproll_deg * M_PI / 180.0;
  o.joint_offset_rad[robot::index(robot::Joint::kRKneePitch)] = -0.5 * lhiproll_deg * M_PI / 180.0;
  o.inertial_offset_rad = {0.004, -0.006};
  o.accepted = true;
  o.verdict = "pushed by the test";
  return o;
}

std::uint64_t wall_ns() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

// What the station hears of a robot before its first command, without the robot's command reader:
// joint and inertial state (cycle 0, standing still) and a detection that found the board, all
// under `robot`'s key, and a reader of the command topic that sees the station's first command.
// Gone with the object (its participant deleted), before the robot's own services start.
class ReadingsWithoutCommandReader {
 public:
  ReadingsWithoutCommandReader(int domain, const std::string& robot)
      : robot_(robot),
        participant_(dds::DdsOptions{domain, "loopback"}, "recovery-test/readings-of-" + robot),
        joints_(participant_, dds::topics::kJointState),
        inertials_(participant_, dds::topics::kInertialState),
        detections_(participant_, dds::topics::kMarkerDetection),
        commands_(participant_, dds::topics::kCalibrationCommand) {}

  // Publishes one cycle of readings (and every 20th a detection); the first MOVE_TO_POSE command
  // to `robot` taken so far, if any.
  std::optional<msg::CalibrationCommand> cycle() {
    const std::uint64_t now = wall_ns();
    msg::JointState j;
    j.robot_id(robot_);
    j.stamp_ns(now);
    j.sequence_number(0);  // the robot's own service numbers from 0 too: no restart is seen
    joints_.write(j);
    msg::InertialState imu;
    imu.robot_id(robot_);
    imu.stamp_ns(now);
    inertials_.write(imu);
    if (cycles_++ % 20 == 0) {
      msg::MarkerDetection d;
      d.robot_id(robot_);
      d.camera(msg::CAMERA_BOTTOM);
      d.image_stamp_ns(now);
      d.found(true);
      d.quality(1.0);
      detections_.write(d);
    }
    for (const auto& c : commands_.take()) {
      if (c.robot_id() == robot_ && c.action() == msg::ACTION_MOVE_TO_POSE) return c;
    }
    return std::nullopt;
  }

 private:
  std::string robot_;
  std::uint64_t cycles_ = 0;
  dds::Participant participant_;
  dds::JointStateWriter joints_;
  dds::InertialStateWriter inertials_;
  dds::MarkerDetectionWriter detections_;
  dds::CalibrationCommandReader commands_;
};

json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) return json();
  return json::parse(in);
}

TEST(StationRecovery, TwoRobotsCalibratedAtTheSameTimeEachReceiveOnlyTheirOwnOffsets) {
  const auto started = Clock::now();
  Rig rig("two", 120);
  rig.solver();
  rig.sensing("nao-a", 3);
  rig.sensing("nao-b", 4);
  rig.detection("nao-a");
  rig.detection("nao-b");
  const std::string json_a = (rig.dir() / "a.json").string();
  const std::string json_b = (rig.dir() / "b.json").string();
  FrontEnd a(rig.calibrate("nao-a", json_a));
  FrontEnd b(rig.calibrate("nao-b", json_b));
  const auto deadline = Clock::now() + 150s;
  bool a_running = true;
  bool b_running = true;
  while ((a_running || b_running) && Clock::now() < deadline) {
    a_running = a.poll();
    b_running = b.poll();
  }
  a.poll();
  b.poll();
  const auto status_a = a.wait(5000ms);
  const auto status_b = b.wait(5000ms);
  ASSERT_TRUE(status_a && *status_a == 0) << "front end of nao-a:\n" << a.log();
  ASSERT_TRUE(status_b && *status_b == 0) << "front end of nao-b:\n" << b.log();
  const json doc_a = read_json(json_a);
  const json doc_b = read_json(json_b);
  ASSERT_TRUE(doc_a.is_object() && doc_b.is_object());
  EXPECT_TRUE(doc_a["applied"].get<bool>()) << a.log();
  EXPECT_TRUE(doc_b["applied"].get<bool>()) << b.log();
  EXPECT_EQ(doc_a["samples"], kPoses);
  EXPECT_EQ(doc_b["samples"], kPoses);
  const json& result_a = doc_a["result"];
  const json& result_b = doc_b["result"];
  EXPECT_EQ(result_a["robot_id"], "nao-a");
  EXPECT_EQ(result_b["robot_id"], "nao-b");
  EXPECT_TRUE(result_a["accepted"].get<bool>()) << a.log();
  EXPECT_TRUE(result_b["accepted"].get<bool>()) << b.log();

  const auto stored_a = offsets_file(rig.config_dir("nao-a"), "nao-a", "after both sessions");
  const auto stored_b = offsets_file(rig.config_dir("nao-b"), "nao-b", "after both sessions");
  ASSERT_TRUE(stored_a && stored_b);
  expect_same_offsets(*stored_a, result_a, "nao-a's file against nao-a's result");
  expect_same_offsets(*stored_b, result_b, "nao-b's file against nao-b's result");
  // Never the other's: the two robots' hidden offsets differ (seeds 3 and 4), so do the results.
  const double a_vs_b = largest_difference_rad(*stored_a, result_b);
  const double b_vs_a = largest_difference_rad(*stored_b, result_a);
  EXPECT_GT(a_vs_b, 1e-3) << "nao-a's file holds nao-b's result";
  EXPECT_GT(b_vs_a, 1e-3) << "nao-b's file holds nao-a's result";
  // And each robot runs on its own: its readings carry its own version and joint offsets.
  for (const auto& [robot, stored] : {std::pair{"nao-a", *stored_a}, std::pair{"nao-b", *stored_b}}) {
    const auto sample = joint_sample_with_version(rig, robot, stored.version);
    ASSERT_TRUE(sample) << robot << " does not run on version " << stored.version;
    const std::size_t knee = robot::index(robot::Joint::kLKneePitch);
    EXPECT_NEAR(applied_rad(*sample, "LKneePitch"), stored.joint_offset_rad[knee], 1e-12) << robot;
  }
  std::cout << "two robots at once: nao-a " << doc_a["wall_s"].get<double>() << " s, nao-b "
            << doc_b["wall_s"].get<double>() << " s (sessions), versions " << stored_a->version << " and "
            << stored_b->version << ", results differ by up to " << a_vs_b * 180 / M_PI << " deg; test "
            << seconds_since(started) << " s\n";
}

TEST(StationRecovery, ALateRobotReceivesItsLatestOffsets) {
  const auto started = Clock::now();
  Rig rig("late", 121);
  rig.solver();
  // Two versions pushed before the robot exists; `push` exits after publishing, so only the
  // station's solver keeps them on the durable topic.
  const fs::path first = rig.dir() / "first.yaml";
  const fs::path second = rig.dir() / "second.yaml";
  offsets::save_offsets(first.string(), pushed_offsets("nao-late", 1.5));
  offsets::save_offsets(second.string(), pushed_offsets("nao-late", -2.5));
  std::this_thread::sleep_for(1000ms);  // the solver's readers are up
  rig.push(first.string());
  rig.push(second.string());
  std::this_thread::sleep_for(500ms);

  rig.sensing("nao-late", 6);
  const auto sample = joint_sample_with_version(rig, "nao-late", 2);
  ASSERT_TRUE(sample) << "the late robot does not run on version 2";
  EXPECT_NEAR(applied_rad(*sample, "LHipRoll"), -2.5 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(applied_rad(*sample, "RKneePitch"), 1.25 * M_PI / 180.0, 1e-12);
  const auto stored = offsets_file(rig.config_dir("nao-late"), "nao-late", "after joining");
  ASSERT_TRUE(stored);
  EXPECT_EQ(stored->version, 2u);
  EXPECT_NEAR(stored->joint_offset_rad[robot::index(robot::Joint::kLHipRoll)], -2.5 * M_PI / 180.0, 1e-12);

  // The station restarted (its writer's history gone) and the robot replaced with an empty config
  // directory: the restarted solver publishes the archive's latest, and the robot takes it.
  rig.stop("sensing-nao-late");
  rig.stop("solver");
  fs::remove_all(rig.config_dir("nao-late"));
  rig.solver();
  rig.sensing("nao-late", 6);
  ASSERT_TRUE(joint_sample_with_version(rig, "nao-late", 2)) << "after the station restarted";
  const auto again = offsets_file(rig.config_dir("nao-late"), "nao-late", "after the station restarted");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->version, 2u);
  std::cout << "late robot: received version 2 after joining; test " << seconds_since(started) << " s\n";
}

TEST(StationRecovery, ARobotRestartedMidSessionFinishesWithTheSamplesItHad) {
  const auto started = Clock::now();
  Rig rig("robot", 122);
  const std::string robot = "nao-r";
  rig.solver();
  rig.sensing(robot, 5);
  rig.detection(robot);
  // The robot starts with offsets (version 1), so there is a file to break from the beginning.
  const fs::path initial = rig.dir() / "initial.yaml";
  offsets::save_offsets(initial.string(), pushed_offsets(robot, 0.8));
  std::this_thread::sleep_for(1000ms);
  rig.push(initial.string());
  ASSERT_TRUE(joint_sample_with_version(rig, robot, 1));
  ASSERT_TRUE(offsets_file(rig.config_dir(robot), robot, "before the session"));

  const std::string json_out = (rig.dir() / "result.json").string();
  FrontEnd front(rig.calibrate(robot, json_out));
  constexpr int kBeforeKill = 3;
  ASSERT_TRUE(front.read_until([&](const std::string&) { return front.captured() >= kBeforeKill; }, 60s))
      << front.log();
  offsets_file(rig.config_dir(robot), robot, "before the kill");
  rig.stop("sensing-" + robot, SIGKILL);
  const auto killed_at = Clock::now();
  const auto before = rig.stored_samples(robot);
  offsets_file(rig.config_dir(robot), robot, "after the kill");
  // What a write cut short by the kill would have left: its temporary file, half written.
  const fs::path unfinished = rig.config_dir(robot) / ".offsets.yaml.Xy12Z9";
  std::ofstream(unfinished) << "robot_id: " << robot << "\nversion: 7\njoints_deg: {LHipRo";
  std::this_thread::sleep_for(500ms);
  rig.sensing(robot, 5);  // the same robot: same seed, same config directory
  ASSERT_TRUE(joint_sample_with_version(rig, robot, 1))
      << "the restarted robot does not run on its stored version";
  const auto reloaded = offsets_file(rig.config_dir(robot), robot, "after the restart");
  ASSERT_TRUE(reloaded);
  EXPECT_EQ(reloaded->version, 1u);
  EXPECT_FALSE(fs::exists(unfinished)) << "the restarted robot left the unfinished write behind";

  auto status = front.finish(120s);
  ASSERT_TRUE(status.has_value()) << "the front end did not end\n" << front.log();
  std::string resumed_log;
  if (*status != 0) {
    // Allowed: the session fails with a clear message, and --resume completes it.
    EXPECT_NE(front.log().find(robot), std::string::npos) << front.log();
    const std::string& log = front.log();
    const std::size_t last = log.rfind('\n', log.size() >= 2 ? log.size() - 2 : 0);
    std::cout << "the session failed (exit " << *status
              << "): " << log.substr(last == std::string::npos ? 0 : last + 1);
    offsets_file(rig.config_dir(robot), robot, "after the failed session");
    FrontEnd resumed(rig.calibrate(robot, json_out, true));
    status = resumed.finish(120s);
    resumed_log = resumed.log();
    ASSERT_TRUE(status && *status == 0) << front.log() << "--- resumed:\n" << resumed_log;
    EXPECT_NE(resumed_log.find("with " + std::to_string(before.size()) + " stored samples"),
              std::string::npos)
        << resumed_log;
  }
  std::string noticed;  // the front end's words on the restart, when the session went on
  if (resumed_log.empty()) {
    std::istringstream lines(front.log());
    for (std::string line; std::getline(lines, line);) {
      if (line.find("restarted") != std::string::npos) noticed += line + "\n";
    }
    EXPECT_FALSE(noticed.empty()) << "the session went on without noticing the restart\n" << front.log();
    std::cout << noticed;
  }
  const json doc = read_json(json_out);
  ASSERT_TRUE(doc.is_object());
  EXPECT_EQ(doc["samples"], kPoses);
  EXPECT_TRUE(doc["applied"].get<bool>()) << front.log() << resumed_log;
  ASSERT_TRUE(doc["result"]["accepted"].get<bool>()) << front.log() << resumed_log;
  // The samples captured before the kill are the ones solved: same stamps, their poses announced
  // once in all the output.
  const auto after = rig.stored_samples(robot);
  EXPECT_EQ(after.size(), static_cast<std::size_t>(kPoses));
  int reused = 0;
  for (const auto& [index, stamp] : before) {
    ASSERT_TRUE(after.count(index));
    EXPECT_EQ(after.at(index), stamp) << "sample " << index << " was taken again";
    EXPECT_EQ(front.pose_lines(index) + pose_lines(resumed_log, index), 1) << "pose " << index + 1 << "\n"
                                                                           << front.log() << resumed_log;
    reused += after.at(index) == stamp ? 1 : 0;
  }
  const auto stored = offsets_file(rig.config_dir(robot), robot, "after the session");
  ASSERT_TRUE(stored);
  expect_same_offsets(*stored, doc["result"], "the restarted robot's file against the result");
  std::cout << "robot restarted: " << before.size() << " samples stored before the kill, " << reused
            << " reused, " << kPoses - reused << " taken after it; "
            << (resumed_log.empty() ? "the session continued" : "finished with --resume") << " ("
            << std::count(front.log().begin(), front.log().end(), '\n') << " progress lines); "
            << seconds_since(killed_at) << " s from the kill to the result; test " << seconds_since(started)
            << " s\n";
}

TEST(StationRecovery, AStationKilledMidSessionResumesWithItsStoredSamples) {
  const auto started = Clock::now();
  Rig rig("station", 123);
  const std::string robot = "nao-s";
  rig.solver();
  rig.sensing(robot, 7);
  rig.detection(robot);
  const std::string json_out = (rig.dir() / "result.json").string();
  std::map<int, std::uint64_t> before;
  std::string session;
  constexpr int kBeforeKill = 3;
  {
    FrontEnd front(rig.calibrate(robot, json_out));
    ASSERT_TRUE(front.read_until([&](const std::string&) { return front.captured() >= kBeforeKill; }, 60s))
        << front.log();
    EXPECT_EQ(front.kill9(), 128 + SIGKILL);
    before = rig.stored_samples(robot, &session);
    ASSERT_GE(before.size(), static_cast<std::size_t>(kBeforeKill)) << front.log();
    offsets_file(rig.config_dir(robot), robot, "after the kill");
  }
  EXPECT_FALSE(fs::exists(json_out));
  const auto resumed_at = Clock::now();
  FrontEnd resumed(rig.calibrate(robot, json_out, true));
  const auto status = resumed.finish(120s);
  ASSERT_TRUE(status && *status == 0) << resumed.log();
  EXPECT_NE(resumed.log().find("resuming session " + session + " with " + std::to_string(before.size()) +
                               " stored samples"),
            std::string::npos)
      << resumed.log();
  // Only the poses without a stored sample were visited again.
  for (const auto& [index, stamp] : before) EXPECT_EQ(resumed.pose_lines(index), 0) << "pose " << index + 1;
  EXPECT_EQ(resumed.all_pose_lines(), kPoses - static_cast<int>(before.size())) << resumed.log();
  const json doc = read_json(json_out);
  ASSERT_TRUE(doc.is_object());
  EXPECT_EQ(doc["session_id"], session);
  EXPECT_EQ(doc["samples"], kPoses);
  EXPECT_TRUE(doc["result"]["accepted"].get<bool>()) << resumed.log();
  EXPECT_EQ(doc["result"]["samples"], kPoses);
  EXPECT_TRUE(doc["applied"].get<bool>()) << resumed.log();
  const auto after = rig.stored_samples(robot);
  EXPECT_EQ(after.size(), static_cast<std::size_t>(kPoses));
  int reused = 0;
  for (const auto& [index, stamp] : before) {
    ASSERT_TRUE(after.count(index));
    EXPECT_EQ(after.at(index), stamp) << "sample " << index << " was taken again";
    reused += after.at(index) == stamp ? 1 : 0;
  }
  const auto stored = offsets_file(rig.config_dir(robot), robot, "after the resumed session");
  ASSERT_TRUE(stored);
  expect_same_offsets(*stored, doc["result"], "the robot's file against the resumed session's result");
  std::cout << "station killed: " << before.size() << " samples stored before the kill, " << reused
            << " reused, " << resumed.all_pose_lines() << " poses visited after --resume; resumed session "
            << seconds_since(resumed_at) << " s; test " << seconds_since(started) << " s\n";
}

// The station's first command is written before the robot's command reader exists: the readings
// the station waits for come from the test until it sees that command, and only then are the
// robot's services started. Without the resend of an unanswered command the robot never receives
// it and the session ends after settle_timeout_s ("it never answered the command").
TEST(StationRecovery, ARobotWhoseCommandReaderMatchedAfterTheFirstCommandIsSentItAgain) {
  const auto started = Clock::now();
  constexpr int kDomain = 125;
  Rig rig("late-reader", kDomain);
  const std::string robot = "nao-l";
  rig.solver();
  const std::string json_out = (rig.dir() / "result.json").string();
  FrontEnd front(rig.calibrate(robot, json_out));
  std::optional<msg::CalibrationCommand> first;
  {
    ReadingsWithoutCommandReader readings(kDomain, robot);
    const auto deadline = Clock::now() + 60s;
    while (!first && Clock::now() < deadline && front.poll()) {
      first = readings.cycle();
      std::this_thread::sleep_for(10ms);
    }
  }
  ASSERT_TRUE(first) << "the station sent no pose command\n" << front.log();
  const auto written_at = Clock::now();
  rig.sensing(robot, 8);
  rig.detection(robot);
  const auto status = front.finish(150s);
  ASSERT_TRUE(status && *status == 0) << front.log();
  const std::string resent = "robot " + robot + " has not answered command " +
                             std::to_string(first->command_id()) + "; sending it again";
  EXPECT_NE(front.log().find(resent), std::string::npos) << front.log();
  const json doc = read_json(json_out);
  ASSERT_TRUE(doc.is_object());
  EXPECT_EQ(doc["samples"], kPoses);
  EXPECT_TRUE(doc["result"]["accepted"].get<bool>()) << front.log();
  EXPECT_TRUE(doc["applied"].get<bool>()) << front.log();
  const auto stored = offsets_file(rig.config_dir(robot), robot, "after the session");
  ASSERT_TRUE(stored);
  expect_same_offsets(*stored, doc["result"], "the robot's file against the result");
  std::cout << "late command reader: command " << first->command_id() << " written before the robot started, "
            << "session " << seconds_since(written_at) << " s from then; test " << seconds_since(started)
            << " s\n";
}

}  // namespace
}  // namespace naoloop
