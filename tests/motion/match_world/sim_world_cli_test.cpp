// `naoloop sim-world`: its help, bad options exit 2 naming them, a bounded run with no robot software
// connected steps the world and writes its figures, with standing or walking opponents.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <fstream>
#include <string>
#include <thread>

#include "platform/util/child_process.h"
#include "support/process_helpers.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;

std::string naoloop_bin() { return std::string(NAOLOOP_BIN_DIR) + "/naoloop"; }

TEST(SimWorldCli, HelpNamesTheOptions) {
  std::string out;
  ASSERT_EQ(test::run({naoloop_bin(), "sim-world", "--help"}, &out), 0) << out;
  for (const char* option : {"--robots", "--opponents", "--seed", "--lola-dir", "--cycles", "--real-time"}) {
    EXPECT_NE(out.find(option), std::string::npos) << option;
  }
}

TEST(SimWorldCli, BadOptionsExitTwoNamingThem) {
  const std::string dir = test::fresh_dir("sim-world-bad").string();
  struct Case {
    std::vector<std::string> args;
    std::string named;
  };
  const std::vector<Case> cases = {
      {{"--lola-dir", dir, "--robots", "6"}, "--robots"},
      {{"--lola-dir", dir, "--robots", "0"}, "--robots"},
      {{"--lola-dir", dir, "--opponents", "many"}, "--opponents"},
      {{"--robots", "2"}, "--lola-dir"},
      {{"--lola-dir", "/proc/naoloop-no-such-dir"}, "--lola-dir"},
      {{"--lola-dir", dir, "--cycles", "-3"}, "--cycles"},
      {{"--lola-dir", dir, "--answer-timeout-cycles", "0"}, "--answer-timeout-cycles"},
      {{"--lola-dir", dir, "--images-out", "/proc/naoloop-no-such-dir"}, "--images-out"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> argv = {naoloop_bin(), "sim-world"};
    argv.insert(argv.end(), c.args.begin(), c.args.end());
    std::string out;
    EXPECT_EQ(test::run(argv, &out), 2) << c.named << ": " << out;
    EXPECT_NE(out.find(c.named), std::string::npos) << out;
  }
}

TEST(SimWorldCli, ABoundedRunStepsTheWorldAndWritesItsFigures) {
  const auto dir = test::fresh_dir("sim-world-run");
  const std::string stats = (dir / "stats.json").string();
  std::string out;
  ASSERT_EQ(test::run({naoloop_bin(), "sim-world", "--robots", "2", "--opponents", "static", "--seed", "3",
                       "--cycles", "100", "--lola-dir", (dir / "lola").string(), "--stats-out", stats,
                       "--progress-every-s", "0.6", "--images-out", (dir / "images").string()},
                      &out),
            0)
      << out;
  EXPECT_NE(out.find("sim-world: cycle 50 "), std::string::npos) << out;
  EXPECT_NE(out.find("100 cycles"), std::string::npos) << out;
  const nlohmann::json figures = test::read_json(stats);
  ASSERT_TRUE(figures.is_object()) << out;
  EXPECT_EQ(figures["cycles"], 100);
  ASSERT_EQ(figures["robots"].size(), 2u);
  EXPECT_EQ(figures["robots"][0]["frames"], 0);  // nobody connected
  for (const char* image : {"robot1_top.png", "robot1_bottom.png", "robot2_top.png", "robot2_bottom.png"}) {
    EXPECT_GT(std::filesystem::file_size(dir / "images" / image), 1000u) << image;
  }
}

TEST(SimWorldCli, WalkingOpponentsAreAcceptedAndTheWorldRunsWithThem) {
  std::string help;
  ASSERT_EQ(test::run({naoloop_bin(), "sim-world", "--help"}, &help), 0) << help;
  EXPECT_NE(help.find("walking"), std::string::npos) << help;
  const auto dir = test::fresh_dir("sim-world-walking");
  const std::string stats = (dir / "stats.json").string();
  std::string out;
  ASSERT_EQ(test::run({naoloop_bin(), "sim-world", "--robots", "1", "--opponents", "walking", "--cycles",
                       "50", "--lola-dir", (dir / "lola").string(), "--stats-out", stats},
                      &out),
            0)
      << out;
  EXPECT_EQ(test::read_json(stats)["cycles"], 50) << out;
}

TEST(SimWorldCli, UntilStoppedItRunsAndSigintEndsItWithItsFigures) {
  const auto dir = test::fresh_dir("sim-world-stop");
  util::ChildProcess world(
      {naoloop_bin(), "sim-world", "--robots", "1", "--real-time", "--lola-dir", (dir / "lola").string()},
      true);
  ASSERT_TRUE(test::catches_sigint(world, 30s)) << world.how_it_ended();
  // Running: its socket is there.
  for (int k = 0; k < 3000 && !std::filesystem::exists(dir / "lola" / "robot1.sock"); ++k) {
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_TRUE(std::filesystem::exists(dir / "lola" / "robot1.sock"));
  ASSERT_EQ(::kill(world.pid(), SIGINT), 0);
  std::string output;
  while (auto line = world.read_line(20000ms)) output += *line + "\n";
  const auto status = world.wait(20000ms);
  ASSERT_TRUE(status.has_value()) << "still running 20 s after SIGINT";
  EXPECT_EQ(*status, 0) << world.how_it_ended() << "\n" << output;
  EXPECT_NE(output.find(" cycles, "), std::string::npos) << output;
  EXPECT_FALSE(std::filesystem::exists(dir / "lola" / "robot1.sock"));  // removed at the end
}

}  // namespace
}  // namespace naoloop
