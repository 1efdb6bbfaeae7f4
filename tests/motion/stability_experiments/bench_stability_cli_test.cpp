// `naoloop bench-stability --quick --json`: the JSON scripts read has every key of the interface
// and its figures are consistent (any machine: no timing, no machine-dependent threshold).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "platform/util/child_process.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

TEST(BenchStabilityCli, QuickJsonHasEveryControllerWithConsistentFigures) {
  const fs::path dir = fs::temp_directory_path() / ("naoloop-bench-stability-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string json_path = (dir / "out.json").string();
  util::ChildProcess tool({std::string(NAOLOOP_BIN_DIR) + "/naoloop", "bench-stability", "--quick", "--json",
                           json_path, "--plots", (dir / "plots").string()},
                          true, true);
  std::string text;
  while (auto line = tool.read_line(240000ms)) text += *line + "\n";
  ASSERT_EQ(tool.wait(240000ms).value_or(-1), 0) << text;
  EXPECT_NE(text.find("ratios against unsw"), std::string::npos) << text;
  std::ifstream in(json_path);
  const nlohmann::json doc = nlohmann::json::parse(in);
  ASSERT_TRUE(doc.contains("controllers"));
  for (const char* name : {"none", "unsw", "mrl", "ours"}) {
    ASSERT_TRUE(doc["controllers"].contains(name)) << name;
    const nlohmann::json& c = doc["controllers"][name];
    for (const char* direction : {"front", "back", "side_kick"}) {
      const double impulse = c.at("max_impulse_ns").at(direction).get<double>();
      EXPECT_GE(impulse, 0.0) << name << " " << direction;
      EXPECT_LE(impulse, 8.0) << name << " " << direction;
    }
    EXPECT_GE(c.at("settle_s").get<double>(), 0.0);
    EXPECT_GE(c.at("peak_torso_rad").get<double>(), 0.0);
    EXPECT_LT(c.at("peak_torso_rad").get<double>(), 3.2);
    EXPECT_GE(c.at("falls").get<int>(), 0);
    EXPECT_LE(c.at("falls").get<int>(), c.at("runs").get<int>());
    EXPECT_GE(c.at("max_speed_mps").get<double>(), 0.0);
    EXPECT_GE(c.at("incline_deg_survived").get<double>(), 0.0);
  }
  EXPECT_TRUE(fs::exists(dir / "plots" / "kick_side.png"));
  fs::remove_all(dir);
}

TEST(TuneBalanceCli, WritesAGainsSectionThatSaysHowItWasMade) {
  const fs::path out = fs::temp_directory_path() / ("naoloop-tune-" + std::to_string(::getpid()) + ".yaml");
  util::ChildProcess tool({std::string(NAOLOOP_BIN_DIR) + "/naoloop", "tune-balance", "--controller", "unsw",
                           "--method", "nelder-mead", "--iterations", "1", "--quick", "--out", out.string()},
                          true, true);
  std::string text;
  while (auto line = tool.read_line(240000ms)) text += *line + "\n";
  ASSERT_EQ(tool.wait(240000ms).value_or(-1), 0) << text;
  std::ifstream in(out);
  std::stringstream yaml;
  yaml << in.rdbuf();
  EXPECT_NE(yaml.str().find("# Tuned by: naoloop tune-balance --controller unsw --method nelder-mead"),
            std::string::npos)
      << yaml.str();
  EXPECT_NE(yaml.str().find("unsw:\n  divisor: "), std::string::npos) << yaml.str();
  fs::remove(out);
}

TEST(TuneBalanceCli, TyreusLuybenOnAControllerWithoutProportionalGainExitsTwo) {
  util::ChildProcess tool({std::string(NAOLOOP_BIN_DIR) + "/naoloop", "tune-balance", "--controller", "unsw",
                           "--method", "tyreus-luyben"},
                          true, true);
  std::string text;
  while (auto line = tool.read_line(60000ms)) text += *line + "\n";
  EXPECT_EQ(tool.wait(60000ms).value_or(-1), 2) << text;  // unsw has no P gain: bad input
}

}  // namespace
}  // namespace naoloop
