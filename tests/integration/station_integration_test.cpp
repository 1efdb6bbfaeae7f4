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
  // The station kept every sample of the session on disk, in the solver's samples format.
  bool found_samples = false;
  for (const auto& entry : fs::recursive_directory_iterator(dir / "work" / "station" / "sessions")) {
    if (entry.path().filename() == "samples.json") found_samples = true;
  }
  EXPECT_TRUE(found_samples);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace naoloop
