// The whole calibration over DDS with real processes: simulated robot (sensing + marker detection),
// solver service and the station front end, through `naoloop demo`.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/process_helpers.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

const std::string kBin = NAOLOOP_BIN_DIR;

TEST(StationIntegration, AFullCalibrationOverDdsRecoversTheHiddenOffsetsAndAppliesThem) {
  const fs::path dir = test::fresh_dir("station-it");
  const std::string json_path = (dir / "demo.json").string();
  const auto [status, log] = test::run_command({kBin + "/naoloop", "demo", "--domain", "117", "--seed", "2",
                                                "--work-dir", (dir / "work").string(), "--json", json_path},
                                               300000ms, test::Stderr::kInherited);
  ASSERT_EQ(status, 0) << log;
  const auto doc = test::read_json(json_path);
  EXPECT_TRUE(doc["accepted"].get<bool>());
  EXPECT_TRUE(doc["applied"].get<bool>());
  EXPECT_EQ(doc["samples"], doc["poses"]);
  ASSERT_GE(doc["params"].size(), 20u);
  // Every estimate within 3 of its reported standard deviations: the solver whitens the error of
  // the joint readings that all residuals of a sample share, so its sigmas are honest.
  for (const auto& p : doc["params"]) {
    const double error = std::abs(p["estimated_deg"].get<double>() - p["true_deg"].get<double>());
    EXPECT_LE(error, 3.0 * p["sigma_deg"].get<double>()) << p["name"] << "\n" << log;
  }
  EXPECT_LT(doc["ground_error_mm"]["1m"].get<double>(), 5.0) << log;
  EXPECT_LT(doc["ground_error_mm"]["3m"].get<double>(), 40.0) << log;
  // The robot stored the offsets it runs on.
  EXPECT_TRUE(fs::exists(dir / "work" / "robot" / "offsets.yaml"));
  // The station kept every sample of the session on disk, one file each, and nothing else of them.
  std::size_t wire_files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir / "work" / "station" / "sessions")) {
    if (entry.path().parent_path().filename() == "wire" && entry.path().extension() == ".json") ++wire_files;
    EXPECT_NE(entry.path().filename(), "samples.json") << "a second copy of the samples: " << entry.path();
  }
  EXPECT_EQ(wire_files, doc["samples"].get<std::size_t>()) << log;
  // `naoloop solve --session-dir` solves the stored session again, with the solver service's own
  // defaults: the same estimates.
  fs::path session_dir;
  for (const auto& entry : fs::recursive_directory_iterator(dir / "work" / "station" / "sessions")) {
    if (entry.is_directory() && entry.path().filename() == "wire") session_dir = entry.path().parent_path();
  }
  ASSERT_FALSE(session_dir.empty());
  const std::string again_path = (dir / "again.json").string();
  const auto again = test::run_command(
      {kBin + "/naoloop", "solve", "--session-dir", session_dir.string(), "--json", again_path});
  ASSERT_EQ(again.status, 0) << again.output;
  const auto solved = test::read_json(again_path);
  ASSERT_TRUE(solved.is_object()) << again.output;
  EXPECT_EQ(solved["samples"].size(), doc["samples"].get<std::size_t>()) << again.output;
  std::size_t compared = 0;
  for (const auto& p : doc["params"]) {
    for (const auto& q : solved["parameters"]) {
      if (q["name"] != p["name"]) continue;
      EXPECT_NEAR(q["estimate_deg"].get<double>(), p["estimated_deg"].get<double>(), 1e-6) << p["name"];
      ++compared;
    }
  }
  EXPECT_EQ(compared, doc["params"].size()) << again.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace naoloop
