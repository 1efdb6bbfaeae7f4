// The sensing service and a reader in separate processes, over the loopback profile: content,
// key and rate of what crosses the wire, locators that stay on this host, clean shutdown.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "platform/util/child_process.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;
using util::ChildProcess;

const std::string kBin = NAOLOOP_BIN_DIR;
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

std::vector<nlohmann::json> read_json_lines(ChildProcess& process, std::size_t count,
                                            std::chrono::milliseconds timeout) {
  std::vector<nlohmann::json> lines;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (lines.size() < count && std::chrono::steady_clock::now() < deadline) {
    auto line = process.read_line(
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()));
    if (!line) break;
    lines.push_back(nlohmann::json::parse(*line));
  }
  return lines;
}

TEST(SensingIntegration, JointStateArrivesInAnotherProcessWithKeyContentAndRate) {
  const std::string domain = "110";
  ChildProcess sensing({kBin + "/naoloop-sensing", "--robot", "nao-7", "--seed", "3", "--domain", domain,
                        "--image-rate-hz", "0"},
                       false, true);
  ChildProcess echo({kBin + "/naoloop", "echo", "naoloop/joint_state", "--count", "200", "--timeout-s", "20",
                     "--domain", domain});
  const auto samples = read_json_lines(echo, 200, 25000ms);
  ASSERT_EQ(samples.size(), 200u);
  EXPECT_EQ(echo.wait(5000ms).value_or(-1), 0);
  for (const auto& s : samples) {
    ASSERT_EQ(s["robot_id"], "nao-7");
    ASSERT_EQ(s["position_rad"].size(), 25u);
    EXPECT_FALSE(s["moving"].get<bool>());
    // Standing with knees bent, the head straight.
    EXPECT_GT(s["position_rad"]["LKneePitch"].get<double>(), 0.3);
    EXPECT_NEAR(s["position_rad"]["HeadYaw"].get<double>(), 0.0, 0.5 * kDegToRad);
    for (const auto& [joint, angle] : s["position_rad"].items()) {
      // Readings follow the commanded angles: head and arms to within backlash and encoder noise,
      // the legs to within the template's compliance (the feet stay put, the offsets bend the legs).
      const bool leg = joint.find("Hip") != std::string::npos || joint.find("Knee") != std::string::npos ||
                       joint.find("Ankle") != std::string::npos;
      EXPECT_NEAR(angle.get<double>(), s["commanded_rad"][joint].get<double>(), (leg ? 6.0 : 0.5) * kDegToRad)
          << joint;
    }
  }
  // Sequence numbers increase; best effort on loopback may drop a few, not many.
  const auto first_seq = samples.front()["sequence_number"].get<std::uint64_t>();
  const auto last_seq = samples.back()["sequence_number"].get<std::uint64_t>();
  EXPECT_GE(last_seq - first_seq, 199u);
  EXPECT_LE(last_seq - first_seq, 220u);
  const double span_s =
      (samples.back()["stamp_ns"].get<std::uint64_t>() - samples.front()["stamp_ns"].get<std::uint64_t>()) *
      1e-9;
  const double rate_hz = static_cast<double>(last_seq - first_seq) / span_s;
  EXPECT_NEAR(rate_hz, 100.0, 5.0);
  EXPECT_EQ(sensing.stop(SIGTERM, 5000ms), 0) << "sensing did not shut down cleanly on SIGTERM";
}

TEST(SensingIntegration, InertialStateIsAtRestUnderGravity) {
  const std::string domain = "111";
  ChildProcess sensing(
      {kBin + "/naoloop-sensing", "--robot", "nao-2", "--domain", domain, "--image-rate-hz", "0"}, false,
      true);
  ChildProcess echo({kBin + "/naoloop", "echo", "inertial_state", "--count", "50", "--timeout-s", "20",
                     "--domain", domain});
  const auto samples = read_json_lines(echo, 50, 25000ms);
  ASSERT_EQ(samples.size(), 50u);
  for (const auto& s : samples) {
    EXPECT_EQ(s["robot_id"], "nao-2");
    EXPECT_NEAR(s["accel_m_s2"][2].get<double>(), 9.81, 0.2);
    EXPECT_NEAR(s["torso_roll_rad"].get<double>(), 0.0, 2.0 * kDegToRad);
    EXPECT_NEAR(s["gyro_rad_s"][1].get<double>(), 0.0, 0.05);
  }
  EXPECT_EQ(sensing.stop(SIGINT, 5000ms), 0) << "sensing did not shut down cleanly on SIGINT";
}

TEST(SensingIntegration, EveryAnnouncedLocatorStaysOnThisHost) {
  const std::string domain = "112";
  ChildProcess sensing(
      {kBin + "/naoloop-sensing", "--robot", "nao-5", "--domain", domain, "--image-rate-hz", "0"}, false,
      true);
  // The service creates its writers after its 2.5 s check that no other robot has its id: wait longer.
  ChildProcess topics(
      {kBin + "/naoloop", "topics", "--json", "--participants", "--wait-s", "5", "--domain", domain});
  std::string text;
  while (auto line = topics.read_line(10000ms)) text += *line + "\n";
  ASSERT_EQ(topics.wait(5000ms).value_or(-1), 0) << text;
  const auto doc = nlohmann::json::parse(text);
  bool found_topic = false;
  for (const auto& t : doc["topics"]) {
    if (t["topic"] == "naoloop/joint_state") {
      found_topic = true;
      EXPECT_EQ(t["type"], "naoloop::msg::JointState");
      EXPECT_EQ(t["writers"], 1);
    }
  }
  EXPECT_TRUE(found_topic) << text;
  ASSERT_FALSE(doc["participants"].empty());
  for (const auto& p : doc["participants"]) {
    ASSERT_FALSE(p["locators"].empty());
    for (const auto& locator : p["locators"]) {
      const std::string l = locator.get<std::string>();
      EXPECT_TRUE(l.rfind("SHM:", 0) == 0 || l.find("[127.0.0.1]") != std::string::npos)
          << p["name"] << " announces " << l;
    }
  }
}

TEST(SensingIntegration, BadArgumentsExitWithUsageError) {
  ChildProcess missing_robot({kBin + "/naoloop-sensing", "--domain", "113"}, true, true);
  EXPECT_EQ(missing_robot.wait(5000ms).value_or(-1), 2);
  ChildProcess bad_domain({kBin + "/naoloop-sensing", "--robot", "x", "--domain", "999"}, true, true);
  EXPECT_EQ(bad_domain.wait(5000ms).value_or(-1), 2);
  ChildProcess unknown_topic({kBin + "/naoloop", "echo", "no_such_topic", "--domain", "113"}, true, true);
  EXPECT_EQ(unknown_topic.wait(5000ms).value_or(-1), 2);
}

// Output (stdout and stderr) of a process until it ends or `limit` passes; its exit status.
std::optional<int> run_to_end(ChildProcess& process, std::string& output, std::chrono::milliseconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < deadline) {
    auto line = process.read_line(200ms);
    if (line)
      output += *line + "\n";
    else if (!process.running())
      break;
  }
  return process.wait(1000ms);
}

ChildProcess sensing_with_output(const std::string& robot, const std::string& domain,
                                 const std::string& dir) {
  return ChildProcess({"/bin/sh", "-c",
                       "exec '" + kBin + "/naoloop-sensing' --robot " + robot + " --domain " + domain +
                           " --image-rate-hz 0 --config-dir '" + dir + "' 2>&1"});
}

TEST(SensingIntegration, ASecondRobotWithTheSameIdIsRefusedNamingTheFirst) {
  const std::string domain = "122";
  const std::string dir = "/tmp/naoloop-sensing-dup-" + std::to_string(::getpid());
  ChildProcess first({kBin + "/naoloop-sensing", "--robot", "nao-dup", "--domain", domain, "--image-rate-hz",
                      "0", "--config-dir", dir + "/first"},
                     false, true);
  ChildProcess echo({kBin + "/naoloop", "echo", "joint_state", "--robot", "nao-dup", "--count", "1",
                     "--timeout-s", "10", "--domain", domain});
  ASSERT_TRUE(echo.read_line(12000ms)) << "the first robot does not publish";
  ChildProcess second = sensing_with_output("nao-dup", domain, dir + "/second");
  std::string output;
  const auto status = run_to_end(second, output, 15000ms);
  ASSERT_TRUE(status.has_value()) << "the second robot with the same id still runs\n" << output;
  EXPECT_EQ(*status, 2) << output;
  EXPECT_NE(output.find("'nao-dup'"), std::string::npos) << output;
  EXPECT_NE(output.find("participant 'sensing/nao-dup'"), std::string::npos) << output;
  EXPECT_TRUE(first.running()) << "the robot that was there first must keep running";

  // A robot that was killed publishes nothing: started again at once, it is not refused.
  first.stop(SIGKILL, 2000ms);
  ChildProcess again = sensing_with_output("nao-dup", domain, dir + "/first");
  std::string again_output;
  EXPECT_FALSE(run_to_end(again, again_output, 5000ms).has_value()) << again_output;
  EXPECT_EQ(again.stop(), 0) << again_output;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace naoloop
