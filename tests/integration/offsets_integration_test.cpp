// Offsets distribution: each robot's sensing service takes only its own offsets from the durable
// topic, stores them atomically, applies them to its readings, and loads them again on restart.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>

#include "calibration/offsets/offsets_archive.h"
#include "calibration/offsets/robot_offsets.h"
#include "calibration/wire/calibration_codec.h"
#include "platform/dds/messages.h"
#include "platform/util/child_process.h"
#include "support/process_helpers.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using util::ChildProcess;

const std::string kBin = NAOLOOP_BIN_DIR;
constexpr std::size_t kLHipRoll = 8;
constexpr std::size_t kRKneePitch = 15;

offsets::RobotOffsets make_offsets(const std::string& robot, std::uint32_t version, double lhiproll_rad) {
  offsets::RobotOffsets o;
  o.robot_id = robot;
  o.version = version;
  o.station_id = "test-station";
  o.joint_offset_rad[kLHipRoll] = lhiproll_rad;
  o.joint_offset_rad[kRKneePitch] = -0.5 * lhiproll_rad;
  o.inertial_offset_rad = {0.01, -0.02};
  o.accepted = true;
  o.verdict = "accepted";
  return o;
}

fs::path fresh_dir(const std::string& name) { return test::fresh_dir("offsets-it-" + name); }

// One joint sample of `robot` with the given offsets version, read by `naoloop echo`.
std::optional<nlohmann::json> joint_sample_with_version(const std::string& domain, const std::string& robot,
                                                        std::uint32_t version) {
  for (int attempt = 0; attempt < 40; ++attempt) {
    ChildProcess echo({kBin + "/naoloop", "echo", "joint_state", "--robot", robot, "--count", "1",
                       "--timeout-s", "5", "--domain", domain});
    auto line = echo.read_line(8000ms);
    if (!line) continue;
    auto sample = nlohmann::json::parse(*line);
    if (sample["offsets_version"] == version) return sample;
    std::this_thread::sleep_for(100ms);
  }
  return std::nullopt;
}

TEST(OffsetsIntegration, EachRobotTakesOnlyItsOwnAppliesStoresAndReloadsThem) {
  const std::string domain = "114";
  const fs::path dir = fresh_dir("own");
  dds::Participant station(dds::DdsOptions{114, "loopback"}, "test-station");
  dds::CalibrationOffsetsWriter writer(station, dds::topics::kCalibrationOffsets);
  // Published before either robot exists: durable, so both receive them when they join.
  ASSERT_TRUE(writer.write(wire::to_message(make_offsets("nao-a", 1, 0.02))));
  ASSERT_TRUE(writer.write(wire::to_message(make_offsets("nao-b", 1, -0.03))));
  {
    ChildProcess a({kBin + "/naoloop-sensing", "--robot", "nao-a", "--domain", domain, "--config-dir",
                    (dir / "a").string(), "--image-rate-hz", "0"},
                   false, true);
    ChildProcess b({kBin + "/naoloop-sensing", "--robot", "nao-b", "--domain", domain, "--config-dir",
                    (dir / "b").string(), "--image-rate-hz", "0"},
                   false, true);
    auto sample_a = joint_sample_with_version(domain, "nao-a", 1);
    auto sample_b = joint_sample_with_version(domain, "nao-b", 1);
    ASSERT_TRUE(sample_a && sample_b);
    const auto applied = [](const nlohmann::json& s, const char* joint) {
      return s["position_rad"][joint].get<double>() - s["raw_position_rad"][joint].get<double>();
    };
    EXPECT_NEAR(applied(*sample_a, "LHipRoll"), 0.02, 1e-12);
    EXPECT_NEAR(applied(*sample_a, "RKneePitch"), -0.01, 1e-12);
    EXPECT_NEAR(applied(*sample_b, "LHipRoll"), -0.03, 1e-12);
    EXPECT_NEAR(applied(*sample_a, "HeadYaw"), 0.0, 1e-15);
    // A newer version for robot a only.
    ASSERT_TRUE(writer.write(wire::to_message(make_offsets("nao-a", 2, 0.04))));
    auto newer_a = joint_sample_with_version(domain, "nao-a", 2);
    ASSERT_TRUE(newer_a);
    EXPECT_NEAR(applied(*newer_a, "LHipRoll"), 0.04, 1e-12);
    EXPECT_EQ(offsets::load_offsets((dir / "a" / "offsets.yaml").string()).version, 2u);
    EXPECT_EQ(offsets::load_offsets((dir / "b" / "offsets.yaml").string()).version, 1u);
    EXPECT_EQ(a.stop(), 0);
    EXPECT_EQ(b.stop(), 0);
  }
  // Restarted with no station on the network: the stored offsets are loaded and applied.
  dds::Participant quiet(dds::DdsOptions{115, "loopback"}, "nobody");
  ChildProcess a_again({kBin + "/naoloop-sensing", "--robot", "nao-a", "--domain", "115", "--config-dir",
                        (dir / "a").string(), "--image-rate-hz", "0"},
                       false, true);
  auto restarted = joint_sample_with_version("115", "nao-a", 2);
  ASSERT_TRUE(restarted);
  EXPECT_NEAR(restarted->at("position_rad")["LHipRoll"].get<double>() -
                  restarted->at("raw_position_rad")["LHipRoll"].get<double>(),
              0.04, 1e-12);
  fs::remove_all(dir);
}

TEST(OffsetsIntegration, InvalidOffsetsAreRejectedAndTheStoredFileKept) {
  const std::string domain = "116";
  const fs::path dir = fresh_dir("invalid");
  offsets::save_offsets((dir / "offsets.yaml").string(), make_offsets("nao-c", 3, 0.01));
  ChildProcess c({kBin + "/naoloop-sensing", "--robot", "nao-c", "--domain", domain, "--config-dir",
                  dir.string(), "--image-rate-hz", "0"},
                 false, true);
  ASSERT_TRUE(joint_sample_with_version(domain, "nao-c", 3));
  dds::Participant station(dds::DdsOptions{116, "loopback"}, "bad-station");
  dds::CalibrationOffsetsWriter writer(station, dds::topics::kCalibrationOffsets);
  msg::CalibrationOffsets bad = wire::to_message(make_offsets("nao-c", 4, 0.01));
  auto joints = bad.joint_offset_rad();
  joints[kLHipRoll] = std::nan("");
  bad.joint_offset_rad(joints);
  ASSERT_TRUE(writer.write(bad));
  std::this_thread::sleep_for(1500ms);
  auto sample = joint_sample_with_version(domain, "nao-c", 3);
  ASSERT_TRUE(sample);
  EXPECT_EQ(offsets::load_offsets((dir / "offsets.yaml").string()).version, 3u);
  fs::remove_all(dir);
}

// One joint sample of `robot` (any offsets version).
std::optional<nlohmann::json> joint_sample(const std::string& domain, const std::string& robot) {
  ChildProcess echo({kBin + "/naoloop", "echo", "joint_state", "--robot", robot, "--count", "1",
                     "--timeout-s", "5", "--domain", domain});
  auto line = echo.read_line(8000ms);
  if (!line) return std::nullopt;
  return nlohmann::json::parse(*line);
}

// `naoloop offsets push FILE` with its output (stdout and stderr); the exit status. The wait for the
// robot's reader ends as soon as it is matched, so a generous one costs nothing on an idle machine and
// keeps a loaded one from publishing before discovery has found the robot.
int push(const std::string& domain, const fs::path& archive, const fs::path& file, std::string& output) {
  ChildProcess p({"/bin/sh", "-c",
                  "exec '" + kBin + "/naoloop' offsets push '" + file.string() + "' --archive '" +
                      archive.string() + "' --wait-s 15 --domain " + domain + " 2>&1"});
  while (auto line = p.read_line(40000ms)) output += *line + "\n";
  return p.wait(5000ms).value_or(-1);
}

TEST(OffsetsIntegration, AnIncompleteInconsistentOrNonFinitePushIsRefusedAndNothingReachesTheRobot) {
  const std::string domain = "129";  // a domain of its own (the station recovery test uses 121)
  const fs::path dir = fresh_dir("push");
  const fs::path archive_dir = dir / "archive";
  offsets::OffsetsArchive archive(archive_dir.string());
  offsets::RobotOffsets current;
  for (int v = 1; v <= 3; ++v) current = archive.store_next(make_offsets("nao-d", 0, 0.01 * v));
  ASSERT_EQ(current.version, 3u);
  offsets::save_offsets((dir / "robot" / "offsets.yaml").string(), current);
  ChildProcess robot({kBin + "/naoloop-sensing", "--robot", "nao-d", "--domain", domain, "--config-dir",
                      (dir / "robot").string(), "--image-rate-hz", "0"},
                     false, true);
  ASSERT_TRUE(joint_sample_with_version(domain, "nao-d", 3));

  offsets::RobotOffsets next = make_offsets("nao-d", 3, 0.05);
  next.parameters = {{"LHipRoll", 0.05, 0.001}, {"ImuRoll", -0.01, 0.001}};
  const std::string good = offsets::to_yaml(next);
  std::map<std::string, std::string> bad;
  bad["truncated"] = good.substr(0, good.find("  RHipPitch:"));  // cut in the middle of joints_deg
  bad["without-cameras"] = good.substr(0, good.find("camera_top_deg:"));
  bad["inconsistent"] =
      std::regex_replace(good, std::regex("name: LHipRoll, value: [^,]*"), "name: LHipRoll, value: 4.5");
  bad["not-finite"] = std::regex_replace(good, std::regex("(LKneePitch: \\{offset: )[^,]*"), "$1.nan");
  for (const auto& [name, text] : bad) {
    ASSERT_NE(text, good) << name;
    const fs::path file = dir / (name + ".yaml");
    std::ofstream(file) << text;
    std::string output;
    EXPECT_EQ(push(domain, archive_dir, file, output), 2) << name << ": " << output;
    EXPECT_NE(output.find(file.string()), std::string::npos)
        << name << ": the refusal does not name the file\n"
        << output;
    EXPECT_EQ(archive.history("nao-d").size(), 3u) << name << ": stored";
  }
  std::this_thread::sleep_for(1000ms);
  auto sample = joint_sample(domain, "nao-d");
  ASSERT_TRUE(sample);
  EXPECT_EQ((*sample)["offsets_version"], 3) << "the robot took a refused push";
  EXPECT_EQ(offsets::load_offsets((dir / "robot" / "offsets.yaml").string()).version, 3u);

  // The same push, complete: stored as version 4 and applied (so the refusals above are the files').
  std::ofstream(dir / "good.yaml") << good;
  std::string output;
  ASSERT_EQ(push(domain, archive_dir, dir / "good.yaml", output), 0) << output;
  EXPECT_TRUE(joint_sample_with_version(domain, "nao-d", 4));
  fs::remove_all(dir);
}

// The row of `robot` in `naoloop offsets list --json` once it has heard both the live offsets and
// what the robot applies, or the last row heard (null if none). `list` listens for a fixed time, and
// a loaded machine may take longer than that to discover the station and the robot: asked again.
nlohmann::json offsets_list_row(const std::string& domain, const fs::path& archive,
                                const std::string& robot) {
  nlohmann::json last = nullptr;
  for (int attempt = 0; attempt < 4; ++attempt) {
    ChildProcess list({kBin + "/naoloop", "offsets", "list", "--json", "--wait-s", "3", "--archive",
                       archive.string(), "--domain", domain},
                      true, true);
    std::string text;
    while (auto line = list.read_line(10000ms)) text += *line + "\n";
    for (const auto& row : nlohmann::json::parse(text)) {
      if (row["robot_id"] != robot) continue;
      last = row;
      if (row["live_version"] != 0 && row.contains("applied_version")) return row;
    }
  }
  return last;
}

TEST(OffsetsIntegration, ARobotReportsTheOffsetsOfItsStoredFileNotAnotherStationsOfTheSameVersion) {
  const std::string domain = "139";  // a domain of its own (the station recovery test uses 123)
  const fs::path dir = fresh_dir("applied");
  offsets::RobotOffsets stored = make_offsets("nao-e", 3, 0.02);
  stored.station_id = "station-a";
  stored.stamp_ns = 1111;
  offsets::save_offsets((dir / "robot" / "offsets.yaml").string(), stored);
  // Another station's version 3 of the same robot, live on the durable topic before the robot starts.
  offsets::RobotOffsets other = make_offsets("nao-e", 3, -0.04);
  other.station_id = "station-b";
  other.stamp_ns = 2222;
  dds::Participant station(dds::DdsOptions{std::stoi(domain), "loopback"}, "station-b");
  dds::CalibrationOffsetsWriter writer(station, dds::topics::kCalibrationOffsets);
  ASSERT_TRUE(writer.write(wire::to_message(other)));
  ChildProcess robot({kBin + "/naoloop-sensing", "--robot", "nao-e", "--domain", domain, "--config-dir",
                      (dir / "robot").string(), "--image-rate-hz", "0"},
                     false, true);
  auto sample = joint_sample_with_version(domain, "nao-e", 3);
  ASSERT_TRUE(sample);
  const auto in_file = offsets::load_offsets((dir / "robot" / "offsets.yaml").string());
  EXPECT_EQ((*sample)["offsets_station_id"], in_file.station_id);
  EXPECT_EQ((*sample)["offsets_stamp_ns"], in_file.stamp_ns);
  EXPECT_NEAR((*sample)["position_rad"]["LHipRoll"].get<double>() -
                  (*sample)["raw_position_rad"]["LHipRoll"].get<double>(),
              in_file.joint_offset_rad[kLHipRoll], 1e-12);
  // `naoloop offsets list` sees what the robot applies, and that it is not the live version 3.
  auto row = offsets_list_row(domain, dir / "archive", "nao-e");
  ASSERT_FALSE(row.is_null());
  EXPECT_EQ(row["live_version"], 3);
  EXPECT_EQ(row["applied_version"], 3) << row.dump();
  EXPECT_EQ(row["applied_station_id"], "station-a") << row.dump();
  EXPECT_EQ(row["applies_live"], false) << row.dump();

  // A newer version is stored, then applied and reported as what the file now holds.
  other.version = 4;
  ASSERT_TRUE(writer.write(wire::to_message(other)));
  sample = joint_sample_with_version(domain, "nao-e", 4);
  ASSERT_TRUE(sample);
  const auto newer_file = offsets::load_offsets((dir / "robot" / "offsets.yaml").string());
  EXPECT_EQ(newer_file.version, 4u);
  EXPECT_EQ((*sample)["offsets_station_id"], newer_file.station_id);
  EXPECT_EQ((*sample)["offsets_stamp_ns"], newer_file.stamp_ns);
  row = offsets_list_row(domain, dir / "archive", "nao-e");
  EXPECT_EQ(row["applies_live"], true) << row.dump();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace naoloop
