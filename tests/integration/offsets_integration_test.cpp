// Offsets distribution: each robot's sensing service takes only its own offsets from the durable
// topic, stores them atomically, applies them to its readings, and loads them again on restart.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "dds/messages.h"
#include "wire/calibration_codec.h"
#include "offsets/robot_offsets.h"
#include "util/child_process.h"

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

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("naoloop-offsets-it-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// One joint sample of `robot` with the given offsets version, read by `naoloop echo`.
std::optional<nlohmann::json> joint_sample_with_version(const std::string& domain, const std::string& robot,
                                                        std::uint32_t version) {
  for (int attempt = 0; attempt < 40; ++attempt) {
    ChildProcess echo({kBin + "/naoloop", "echo", "joint_state", "--robot", robot, "--count", "1", "--timeout-s",
                       "5", "--domain", domain});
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
                    (dir / "a").string(), "--image-rate-hz", "0"}, false, true);
    ChildProcess b({kBin + "/naoloop-sensing", "--robot", "nao-b", "--domain", domain, "--config-dir",
                    (dir / "b").string(), "--image-rate-hz", "0"}, false, true);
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
                        (dir / "a").string(), "--image-rate-hz", "0"}, false, true);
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
  ChildProcess c({kBin + "/naoloop-sensing", "--robot", "nao-c", "--domain", domain, "--config-dir", dir.string(), "--image-rate-hz", "0"},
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

}  // namespace
}  // namespace naoloop
