// The main job with DDS Security on: `naoloop demo --secure` makes a team PKI in its work directory
// and calibrates the robot over secured participants (robot identity for sensing and detection,
// station identity for the solver and the front end).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "platform/util/child_process.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

const std::string kBin = NAOLOOP_BIN_DIR;

TEST(SecureDemo, ACalibrationRunsEndToEndWithSecurityOn) {
  const fs::path dir = fs::temp_directory_path() / ("naoloop-secure-demo-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string json_path = (dir / "demo.json").string();
  util::ChildProcess demo({kBin + "/naoloop", "demo", "--secure", "--domain", "194", "--seed", "3",
                           "--work-dir", (dir / "work").string(), "--json", json_path});
  std::string log;
  while (auto line = demo.read_line(300000ms)) log += *line + "\n";
  const auto status = demo.wait(10000ms);
  ASSERT_TRUE(status.has_value()) << log;
  ASSERT_EQ(*status, 0) << log;
  EXPECT_NE(log.find("DDS Security on"), std::string::npos) << log;
  std::ifstream in(json_path);
  const auto doc = nlohmann::json::parse(in);
  EXPECT_TRUE(doc["secure"].get<bool>());
  EXPECT_TRUE(doc["accepted"].get<bool>());
  EXPECT_TRUE(doc["applied"].get<bool>());
  EXPECT_EQ(doc["samples"], doc["poses"]);
  // The run's PKI: the robot's and the station's identities, keys private.
  for (const char* id : {"nao-1", "demo-station"}) {
    const fs::path key = dir / "work" / "security" / "identities" / id / "key.pem";
    ASSERT_TRUE(fs::exists(key)) << key;
    EXPECT_EQ(fs::status(key).permissions() & (fs::perms::group_all | fs::perms::others_all),
              fs::perms::none);
  }
  EXPECT_TRUE(fs::exists(dir / "work" / "robot" / "offsets.yaml"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace naoloop
