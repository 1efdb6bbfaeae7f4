// `naoloop bench-walk --quick --json --plots`: the JSON scripts read has both engines with every key of
// the interface, figures inside their physical ranges, the figures written; a bad engine name and a robot
// folder without its URDF are exit 2. No timing is judged (cycle_us is only required to be positive).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "platform/util/child_process.h"
#include "support/process_helpers.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

std::string run_tool(const std::vector<std::string>& args, int* code) {
  std::vector<std::string> argv = {std::string(NAOLOOP_BIN_DIR) + "/naoloop", "bench-walk"};
  argv.insert(argv.end(), args.begin(), args.end());
  util::ChildProcess tool(argv, true, true);
  std::string text;
  while (auto line = tool.read_line(900000ms)) text += *line + "\n";
  *code = tool.wait(900000ms).value_or(-1);
  return text;
}

TEST(BenchWalkCli, QuickJsonHasBothEnginesWithEveryKeyInRange) {
  const fs::path dir = fs::temp_directory_path() / ("naoloop-bench-walk-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string json_path = (dir / "out.json").string();
  int code = -1;
  const std::string text =
      run_tool({"--quick", "--json", json_path, "--plots", (dir / "plots").string()}, &code);
  ASSERT_EQ(code, 0) << text;
  std::ifstream in(json_path);
  const nlohmann::json doc = nlohmann::json::parse(in);
  for (const char* engine : {"walk2014", "preview"}) {
    ASSERT_TRUE(doc.at("engines").contains(engine)) << engine;
    const nlohmann::json& e = doc["engines"][engine];
    for (const char* key :
         {"forward_mps", "backward_mps", "sideways_mps", "turn_rad_s", "heading_drift_rad", "speed_ratio",
          "zmp_in_support", "zmp_rms_mm", "max_impulse_ns", "cycle_us", "falls", "runs"}) {
      EXPECT_TRUE(e.contains(key)) << engine << " " << key;
    }
    for (const char* key : {"forward_mps", "backward_mps", "sideways_mps", "turn_rad_s"}) {
      EXPECT_GT(e.at(key).get<double>(), -0.05) << engine << " " << key;  // over the ground: may be ~0
      EXPECT_LT(e.at(key).get<double>(), 3.0) << engine << " " << key;
    }
    EXPECT_GE(e.at("heading_drift_rad").get<double>(), 0.0);
    for (const char* direction : {"front", "back", "side"}) {
      const double impulse = e.at("max_impulse_ns").at(direction).get<double>();
      EXPECT_GE(impulse, 0.0) << engine << " " << direction;
      EXPECT_LE(impulse, 8.0) << engine << " " << direction;
    }
    EXPECT_GT(e.at("cycle_us").get<double>(), 0.0);
    EXPECT_GE(e.at("falls").get<int>(), 0);
    EXPECT_LE(e.at("falls").get<int>(), e.at("runs").get<int>());
    EXPECT_GT(e.at("runs").get<int>(), 0);
  }
  // The preview walk plans a ZMP: its figures are numbers in range; Walk2014 plans none (null).
  const nlohmann::json& p = doc["engines"]["preview"];
  ASSERT_TRUE(p.at("zmp_in_support").is_number()) << p.dump();
  EXPECT_GE(p.at("zmp_in_support").get<double>(), 0.0);
  EXPECT_LE(p.at("zmp_in_support").get<double>(), 1.0);
  EXPECT_GE(p.at("zmp_rms_mm").get<double>(), 0.0);
  EXPECT_TRUE(doc["engines"]["walk2014"].at("zmp_in_support").is_null());
  EXPECT_TRUE(fs::exists(dir / "plots" / "preview_com_zmp_feet.png"));
  EXPECT_TRUE(fs::exists(dir / "plots" / "preview_from_above.png"));
  fs::remove_all(dir);
}

TEST(BenchWalkCli, AnUnknownEngineIsExitTwoNamingTheKnownOnes) {
  std::string text;
  const int code =
      test::run({std::string(NAOLOOP_BIN_DIR) + "/naoloop", "bench-walk", "--engines", "magic"}, &text);
  EXPECT_EQ(code, 2) << text;
  EXPECT_NE(text.find("walk2014"), std::string::npos) << text;
}

TEST(BenchWalkCli, ARobotModelFolderWithoutAUrdfIsExitTwoNamingTheFile) {
  std::string text;
  const int code = test::run(
      {std::string(NAOLOOP_BIN_DIR) + "/naoloop", "bench-walk", "--robot-model", ::testing::TempDir()},
      &text);
  EXPECT_EQ(code, 2) << text;
  EXPECT_NE(text.find("nao.urdf"), std::string::npos) << text;
}

}  // namespace
}  // namespace naoloop
