// Through the fake LoLA (naoloop fake-lola) on DDS domains 185-189: a calibration session end to end,
// and the sensing service's answers when it stops (crouch, then stiffness 0), read from the bytes
// the fake recorded.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "robot_io/lola/codec.h"
#include "robot_io/lola/frame_stream.h"
#include "support/process_helpers.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
const std::string kBin = NAOLOOP_BIN_DIR;

TEST(LolaIntegration, ACalibrationThroughTheFakeLolaRecoversTheHiddenOffsets) {
  const fs::path dir = test::fresh_dir("lola-demo");
  const std::string json_path = (dir / "demo.json").string();
  const auto [status, log] =
      test::run_command({kBin + "/naoloop", "demo", "--robot-io", "lola", "--domain", "185", "--seed", "2",
                         "--work-dir", (dir / "work").string(), "--json", json_path},
                        300000ms, test::Stderr::kInherited);
  ASSERT_EQ(status, 0) << log;
  const auto doc = test::read_json(json_path);
  EXPECT_TRUE(doc["accepted"].get<bool>());
  EXPECT_TRUE(doc["applied"].get<bool>());
  EXPECT_EQ(doc["samples"], doc["poses"]);
  for (const auto& p : doc["params"]) {
    const double error = std::abs(p["estimated_deg"].get<double>() - p["true_deg"].get<double>());
    EXPECT_LE(error, 3.0 * p["sigma_deg"].get<double>() + 0.05) << p["name"] << "\n" << log;
  }
  EXPECT_LT(doc["ground_error_mm"]["1m"].get<double>(), 5.0) << log;
  // Every 12 ms cycle answered in time on an idle machine; on a loaded 2-core machine (parallel
  // builds) up to about a sixth were measured late, so the bound only catches a loop that stalls.
  const auto cycles = doc["lola_cycles"].get<std::uint64_t>();
  EXPECT_GT(cycles, 1000u) << log;
  EXPECT_LT(doc["lola_missed_cycles"].get<double>(), 0.3 * static_cast<double>(cycles)) << log;
  // The answers the fake recorded: the robot was left crouched with stiffness 0 at the end.
  std::ifstream record(dir / "work" / "lola-answers.msgpack", std::ios::binary);
  const lola::Bytes bytes((std::istreambuf_iterator<char>(record)), std::istreambuf_iterator<char>());
  const auto frames = lola::split_frames(bytes);
  ASSERT_GT(frames.size(), 200u);
  const auto last = lola::decode_actuator_frame(frames.back());
  for (double s : last.stiffness) EXPECT_EQ(s, 0.0);
  EXPECT_NEAR(last.position_rad[10], 1.7, 1e-6);  // LKneePitch at the crouch (joint_safety.h)
  fs::remove_all(dir);
}

}  // namespace
}  // namespace naoloop
