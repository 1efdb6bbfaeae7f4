// `naoloop demo` watches the processes it started: a child killed mid-session ends the demo at
// once, with a non-zero exit and a message naming the child and how it ended, and the other
// children are stopped (real processes on loopback DDS).
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "platform/util/child_process.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kBin = NAOLOOP_BIN_DIR;

// The processes whose parent is `parent`, with the path they were started as (argv[0]).
std::vector<std::pair<pid_t, std::string>> children_of(pid_t parent) {
  std::vector<std::pair<pid_t, std::string>> out;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    const auto close = text.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(text.substr(close + 2));
    char state = 0;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid != parent) continue;
    std::ifstream cmdline(entry.path() / "cmdline");
    std::string argv0;
    std::getline(cmdline, argv0, '\0');
    out.emplace_back(static_cast<pid_t>(std::stoi(name)), argv0);
  }
  return out;
}

bool alive(pid_t pid) { return fs::exists("/proc/" + std::to_string(pid)); }

TEST(DemoWatch, ASolverKilledMidSessionEndsTheDemoAtOnceNamingIt) {
  const fs::path dir = fs::temp_directory_path() / ("naoloop-demo-watch-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  // stderr on the same pipe as stdout: the demo's message about the child is on stderr.
  util::ChildProcess demo({"/bin/sh", "-c",
                           "exec '" + kBin + "/naoloop' demo --domain 119 --seed 3 --work-dir '" +
                               (dir / "work").string() + "' 2>&1"});
  std::string log;
  bool in_session = false;
  const auto started = Clock::now();
  while (!in_session && Clock::now() - started < 120s) {
    auto line = demo.read_line(1000ms);
    if (!line) {
      ASSERT_TRUE(demo.running()) << log;
      continue;
    }
    log += *line + "\n";
    in_session = line->find("[2/") != std::string::npos;  // the first sample is behind it
  }
  ASSERT_TRUE(in_session) << log;
  const auto children = children_of(demo.pid());
  pid_t solver = 0;
  for (const auto& [pid, argv0] : children) {
    if (argv0.size() >= 26 && argv0.compare(argv0.size() - 26, 26, "naoloop-calibration-solver") == 0)
      solver = pid;
  }
  ASSERT_NE(solver, 0) << "no solver among the demo's " << children.size() << " children\n" << log;
  ASSERT_EQ(::kill(solver, SIGKILL), 0);
  const auto killed = Clock::now();
  // Without a watch, the demo would go on capturing and then wait 300 s for a result.
  double named_s = -1.0;  // when the demo said which child ended
  while (Clock::now() - killed < 20s) {
    auto line = demo.read_line(200ms);
    if (line) {
      log += *line + "\n";
      if (named_s < 0 && line->find("was killed by signal") != std::string::npos) {
        named_s = std::chrono::duration<double>(Clock::now() - killed).count();
      }
    } else if (!demo.running()) {
      break;
    }
  }
  const auto status = demo.wait(100ms);
  const double noticed_s = std::chrono::duration<double>(Clock::now() - killed).count();
  ASSERT_TRUE(status.has_value()) << "the demo still runs " << noticed_s << " s after its solver was killed\n"
                                  << log;
  EXPECT_NE(*status, 0) << log;
  EXPECT_LT(noticed_s, 5.0) << log;
  EXPECT_GE(named_s, 0.0) << log;
  EXPECT_LT(named_s, 1.5) << log;
  EXPECT_NE(
      log.find("naoloop-calibration-solver (pid " + std::to_string(solver) + ") was killed by signal 9"),
      std::string::npos)
      << log;
  for (const auto& [pid, argv0] : children) EXPECT_FALSE(alive(pid)) << argv0 << " still runs";
  std::cout << "the demo named the killed solver after " << named_s << " s and ended after " << noticed_s
            << " s\n";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace naoloop
