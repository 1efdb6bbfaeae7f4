// The `naoloop observe`, `plan-poses` and `bench-accuracy` commands, when the tool has been built.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "planning_support.h"
#include "support/process_helpers.h"

namespace naoloop::pose_planning {
namespace {

using test::read_json;
using test::run_shell;

std::string tool() { return std::string(NAOLOOP_BIN_DIR) + "/naoloop"; }

TEST(Cli, HelpForEveryCommand) {
  ASSERT_TRUE(std::filesystem::exists(tool())) << "no " << tool();
  std::string out;
  for (const char* command : {"observe", "plan-poses", "bench-accuracy"}) {
    EXPECT_EQ(run_shell(tool() + " " + command + " --help", &out), 0) << command << ": " << out;
    EXPECT_NE(out.find("--json"), std::string::npos) << command;
  }
}

TEST(Cli, ObserveExitCodesAndJson) {
  ASSERT_TRUE(std::filesystem::exists(tool())) << "no " << tool();
  std::string out;
  const std::string json = ::testing::TempDir() + "/observe.json";
  ASSERT_EQ(run_shell(tool() + " observe --json " + json, &out), 0) << out;
  const auto j = read_json(json);
  EXPECT_TRUE(j["full_rank"].get<bool>());
  EXPECT_EQ(j["rank"], j["enabled_parameters"]);
  for (const char* key : {"singular_values", "condition_number", "O1", "O2", "O3", "O4", "O5", "log_det_jtj",
                          "bound_deg", "ground_bound_mm"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(run_shell(tool() + " observe --no-closed-loop --json " + json, &out), 1) << out;
  const auto l = read_json(json);
  EXPECT_FALSE(l["full_rank"].get<bool>());
  EXPECT_EQ(l["unobservable"].size(), 5u);
  EXPECT_EQ(l["unobservable"][0]["text"], "RHipRoll");
  EXPECT_EQ(run_shell(tool() + " observe --poses /nonexistent.yaml", &out), 2) << out;
  EXPECT_EQ(run_shell(tool() + " observe --enable NoSuchJoint", &out), 2) << out;
}

TEST(Cli, PlanPosesWritesAFullRankPoseFile) {
  ASSERT_TRUE(std::filesystem::exists(tool())) << "no " << tool();
  std::string out;
  const std::string poses = ::testing::TempDir() + "/planned.yaml";
  const std::string json = ::testing::TempDir() + "/plan.json";
  ASSERT_EQ(run_shell(tool() + " plan-poses --max-poses 6 --out " + poses + " --json " + json, &out), 0)
      << out;
  const auto j = read_json(json);
  EXPECT_EQ(j["steps"].size(), 6u);
  EXPECT_TRUE(j["targets_met"].get<bool>());
  EXPECT_TRUE(j["fixed_side_verified"].get<bool>());
  ASSERT_EQ(run_shell(tool() + " observe --poses " + poses, &out), 0) << out;
  EXPECT_EQ(run_shell(tool() + " plan-poses --criterion e-optimal", &out), 2) << out;
}

TEST(Cli, BenchAccuracyJsonFields) {
  ASSERT_TRUE(std::filesystem::exists(tool())) << "no " << tool();
  std::string out;
  const std::string json = ::testing::TempDir() + "/bench.json";
  const int code =
      run_shell(tool() + " bench-accuracy --trials 2 --seed 3 --compare-diff --json " + json, &out);
  EXPECT_TRUE(code == 0 || code == 1) << out;  // two trials decide no target
  const auto j = read_json(json);
  for (const char* key :
       {"success_rate", "rms_error_deg", "crlb_deg", "efficiency", "median_solve_ms", "median_iterations",
        "ground_error_mm", "ground_bound_mm", "by_diff", "numeric_over_auto_median_time"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_TRUE(j["ground_error_mm"].contains("1m"));
  EXPECT_TRUE(j["ground_bound_mm"].contains("3m"));
  EXPECT_EQ(j["trials"], 2);
  EXPECT_EQ(run_shell(tool() + " bench-accuracy --trials 1 --noise-px 0", &out), 2) << out;
}

}  // namespace
}  // namespace naoloop::pose_planning
