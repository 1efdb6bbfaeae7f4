// `naoloop bench-localization`: --quick writes the promised JSON, with figures that do not depend on
// the machine (fixed seeds; nothing timed is asserted); --help works; bad input exits 2.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "support/process_helpers.h"

namespace naoloop {
namespace {

const std::string kNaoloop = std::string(NAOLOOP_BIN_DIR) + "/naoloop";

TEST(BenchLocalizationCli, QuickWritesEveryMethodsFiguresUnderThePromisedKeys) {
  const auto dir = test::fresh_dir("bench-localization");
  const std::string json_path = (dir / "bench.json").string();
  std::string output;
  ASSERT_EQ(test::run({kNaoloop, "bench-localization", "--quick", "--json", json_path, "--plots",
                       (dir / "plots").string()},
                      &output),
            0)
      << output;
  EXPECT_NE(output.find("baseline: MRPT 2.5's Monte Carlo localization"), std::string::npos) << output;
  EXPECT_NE(output.find("target"), std::string::npos);
  const nlohmann::json j = test::read_json(json_path);
  ASSERT_TRUE(j.contains("methods")) << j.dump();
  for (const char* method : {"amcl", "fixed_covariance", "baseline", "plain_mcl"}) {
    ASSERT_TRUE(j["methods"].contains(method)) << method;
    const nlohmann::json& m = j["methods"][method];
    for (const char* robot : {"calibrated", "pitch_error_1deg"}) {
      for (const char* key :
           {"position_rmse_m", "position_p95_m", "heading_rmse_deg", "heading_p95_deg", "nees"}) {
        ASSERT_TRUE(m[robot].contains(key)) << method << " " << robot << " " << key;
        EXPECT_TRUE(m[robot][key].is_number());
        EXPECT_GE(m[robot][key].get<double>(), 0.0);
      }
    }
    for (const char* key : {"recovery_median_s", "recovery_p95_s", "false_jumps"}) {
      EXPECT_TRUE(m["kidnap"].contains(key)) << method << " " << key;
    }
    EXPECT_TRUE(m["side_correct"].is_number());
    EXPECT_TRUE(m["update_ms"].is_number());
    EXPECT_GE(m["side_correct"].get<double>(), 0.0);
    EXPECT_LE(m["side_correct"].get<double>(), 1.0);
  }
  // Machine-independent properties of the fixed seed: the calibration-aware filter tracks the walk,
  // finds itself after the kidnap and keeps to the right half; KLD-sampling varies its count (and
  // MRPT's, the baseline's, within 100..2000), plain_mcl's is fixed.
  const nlohmann::json& amcl = j["methods"]["amcl"];
  EXPECT_LT(amcl["calibrated"]["position_rmse_m"].get<double>(), 0.05);
  EXPECT_LT(amcl["calibrated"]["heading_rmse_deg"].get<double>(), 2.0);
  EXPECT_EQ(amcl["kidnap"]["recovered"].get<int>(), amcl["kidnap"]["kidnaps"].get<int>());
  EXPECT_LT(amcl["kidnap"]["recovery_median_s"].get<double>(), 5.0);
  EXPECT_GE(amcl["side_correct"].get<double>(), 0.99);
  EXPECT_LT(amcl["particles_min"].get<int>(), amcl["particles_max"].get<int>());
  const nlohmann::json& baseline = j["methods"]["baseline"];
  EXPECT_GE(baseline["particles_min"].get<int>(), 100);
  EXPECT_LT(baseline["particles_min"].get<int>(), baseline["particles_max"].get<int>());
  EXPECT_LE(baseline["particles_max"].get<int>(), 2000);
  EXPECT_LT(baseline["calibrated"]["position_rmse_m"].get<double>(), 0.1);
  EXPECT_NE(j["notes"].get<std::string>().find("CMonteCarloLocalization2D"), std::string::npos);
  EXPECT_EQ(j["methods"]["plain_mcl"]["particles_min"].get<int>(), 500);
  EXPECT_EQ(j["methods"]["plain_mcl"]["particles_max"].get<int>(), 500);
  EXPECT_FALSE(test::read_text(dir / "plots" / "paths_walk_calibrated.png").empty());
  EXPECT_FALSE(test::read_text(dir / "plots" / "paths_kidnap_calibrated.png").empty());
}

TEST(BenchLocalizationCli, HelpWorks) {
  std::string output;
  EXPECT_EQ(test::run({kNaoloop, "bench-localization", "--help"}, &output), 0);
  EXPECT_NE(output.find("--quick"), std::string::npos) << output;
  EXPECT_NE(output.find("--plots"), std::string::npos) << output;
}

TEST(BenchLocalizationCli, ABadFieldFileOrFlagExitsTwoNamingIt) {
  const auto dir = test::fresh_dir("bench-localization-bad");
  const auto field = dir / "field.yaml";
  {
    std::ofstream f(field);
    f << "name: broken\nlength_m: -9\n";
  }
  std::string output;
  EXPECT_EQ(test::run({kNaoloop, "bench-localization", "--quick", "--field", field.string()}, &output), 2);
  EXPECT_NE(output.find("field.yaml"), std::string::npos) << output;
  EXPECT_NE(output.find("length_m"), std::string::npos) << output;
  EXPECT_EQ(test::run({kNaoloop, "bench-localization", "--field", (dir / "missing.yaml").string()}, &output),
            2);
  EXPECT_NE(output.find("missing.yaml"), std::string::npos) << output;
  EXPECT_EQ(test::run({kNaoloop, "bench-localization", "--seeds", "0"}, &output), 2);
}

}  // namespace
}  // namespace naoloop
