// `naoloop bench-features`: --quick writes the promised JSON with figures that do not depend on the
// machine (fixed seeds; nothing timed is asserted); --help works; bad input exits 2.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "support/process_helpers.h"

namespace naoloop {
namespace {

const std::string kNaoloop = std::string(NAOLOOP_BIN_DIR) + "/naoloop";

TEST(BenchFeaturesCli, QuickWritesEveryConditionsFiguresUnderThePromisedKeys) {
  const auto dir = test::fresh_dir("bench-features");
  const std::string json_path = (dir / "bench.json").string();
  std::string output;
  ASSERT_EQ(test::run({kNaoloop, "bench-features", "--quick", "--json", json_path}, &output), 0) << output;
  EXPECT_NE(output.find("ms/frame"), std::string::npos) << output;
  const nlohmann::json j = test::read_json(json_path);
  for (const char* condition : {"nominal", "hard_image", "pitch_error_1deg"}) {
    ASSERT_TRUE(j["conditions"].contains(condition)) << condition;
    const nlohmann::json& c = j["conditions"][condition];
    EXPECT_EQ(c["frames"].get<int>(), 12) << condition;  // 6 views, both cameras
    EXPECT_TRUE(c["detect_ms_mean"].is_number());
    EXPECT_TRUE(c["detect_ms_p95"].is_number());
    for (const char* type : {"line", "L", "T", "X", "centre_circle", "penalty_mark", "goal_post", "ball"}) {
      ASSERT_TRUE(c["types"].contains(type)) << condition << " " << type;
      const nlohmann::json& t = c["types"][type];
      for (const char* key : {"truths", "detected", "detection_rate", "detections", "false_positives",
                              "false_positives_per_frame", "error_median_m", "error_p95_m", "nees_mean"}) {
        ASSERT_TRUE(t.contains(key)) << condition << " " << type << " " << key;
        EXPECT_GE(t[key].get<double>(), 0.0);
      }
      EXPECT_LE(t["detection_rate"].get<double>(), 1.0);
      EXPECT_LE(t["detected"].get<int>(), t["truths"].get<int>());
      EXPECT_LE(t["false_positives"].get<int>(), t["detections"].get<int>());
    }
  }
  // Machine-independent properties of the fixed seed: the quick views show lines, the detector
  // finds most of them where they are, and an unknown degree of camera pitch moves them more than
  // the image noise does.
  const nlohmann::json& line = j["conditions"]["nominal"]["types"]["line"];
  EXPECT_GT(line["truths"].get<int>(), 100);
  EXPECT_GT(line["detection_rate"].get<double>(), 0.6);
  EXPECT_LT(line["error_median_m"].get<double>(), 0.02);
  EXPECT_GT(j["conditions"]["pitch_error_1deg"]["types"]["line"]["error_median_m"].get<double>(),
            line["error_median_m"].get<double>());
}

TEST(BenchFeaturesCli, HelpWorks) {
  std::string output;
  EXPECT_EQ(test::run({kNaoloop, "bench-features", "--help"}, &output), 0);
  EXPECT_NE(output.find("--quick"), std::string::npos) << output;
  EXPECT_NE(output.find("--seeds"), std::string::npos) << output;
}

TEST(BenchFeaturesCli, ABadFieldFileOrFlagExitsTwoNamingIt) {
  const auto dir = test::fresh_dir("bench-features-bad");
  const auto field = dir / "field.yaml";
  {
    std::ofstream f(field);
    f << "name: broken\nlength_m: -9\n";
  }
  std::string output;
  EXPECT_EQ(test::run({kNaoloop, "bench-features", "--quick", "--field", field.string()}, &output), 2);
  EXPECT_NE(output.find("field.yaml"), std::string::npos) << output;
  EXPECT_EQ(test::run({kNaoloop, "bench-features", "--seeds", "0"}, &output), 2);
  EXPECT_EQ(test::run({kNaoloop, "bench-features", "--views", "x"}, &output), 2);
}

}  // namespace
}  // namespace naoloop
