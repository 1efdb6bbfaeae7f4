// Every naoloop command that waits ends on SIGINT as it says it does: its own stop signal
// (util::StopSignal, turned from the signal by util::StopOnSignal) ends the wait, and the command
// gives what it has (a table, its exit code) instead of being killed by the signal. The signal is
// sent once the process has installed its handler (SigCgt in /proc/<pid>/status), never after a
// guessed delay.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "platform/util/child_process.h"
#include "support/process_helpers.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

const std::string kNaoloop = std::string(NAOLOOP_BIN_DIR) + "/naoloop";
const std::string kDomain = "211";

struct InterruptCase {
  std::string name;
  std::vector<std::string> argv;  // after `naoloop`; every one would wait 120 s without the signal
  int exit_code;
  std::string output_has;  // in its stdout
};

std::vector<InterruptCase> cases() {
  const std::string archive = (fs::temp_directory_path() / "naoloop-interrupt-archive").string();
  return {
      {"Topics", {"topics", "--wait-s", "120"}, 1, "TOPIC"},  // the table; 1: nothing was discovered
      {"Echo", {"echo", "joint_state", "--timeout-s", "120"}, 0, ""},
      {"View", {"view", "--port", "0", "--duration", "120"}, 0, "\"event\":\"stopped\""},
      {"OffsetsList", {"offsets", "list", "--wait-s", "120", "--archive", archive}, 0, "ROBOT"},
      {"PushToNoRobot",
       {"push", "--robot", "nobody", "--impulse-ns", "1", "--direction", "front", "--wait-s", "120"},
       130,
       ""},
  };
}

void PrintTo(const InterruptCase& c, std::ostream* out) { *out << c.name; }

class Interrupt : public ::testing::TestWithParam<InterruptCase> {};

TEST_P(Interrupt, TheCommandEndsWithWhatItHas) {
  const InterruptCase& c = GetParam();
  std::vector<std::string> argv = {kNaoloop};
  argv.insert(argv.end(), c.argv.begin(), c.argv.end());
  argv.insert(argv.end(), {"--domain", kDomain});
  util::ChildProcess process(argv, true);
  ASSERT_TRUE(test::catches_sigint(process, 30s))
      << "the command installed no SIGINT handler: " << process.how_it_ended();
  ASSERT_EQ(::kill(process.pid(), SIGINT), 0);
  std::string output;
  while (auto line = process.read_line(20000ms)) output += *line + "\n";
  const auto status = process.wait(20000ms);
  ASSERT_TRUE(status.has_value()) << "still running 20 s after SIGINT";
  EXPECT_EQ(*status, c.exit_code) << process.how_it_ended() << "\n" << output;
  EXPECT_NE(output.find(c.output_has), std::string::npos) << output;
}

INSTANTIATE_TEST_SUITE_P(Commands, Interrupt, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<InterruptCase>& info) { return info.param.name; });

}  // namespace
}  // namespace naoloop
