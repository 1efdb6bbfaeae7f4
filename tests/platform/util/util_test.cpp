#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "platform/util/child_process.h"
#include "platform/util/safe_name.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;

TEST(ChildProcess, ReadsLinesAndReportsExitCode) {
  util::ChildProcess p({"/bin/sh", "-c", "echo one; echo two; exit 3"});
  EXPECT_EQ(p.read_line(2000ms).value_or(""), "one");
  EXPECT_EQ(p.read_line(2000ms).value_or(""), "two");
  EXPECT_FALSE(p.read_line(2000ms).has_value());
  EXPECT_EQ(p.wait(2000ms).value_or(-1), 3);
}

TEST(ChildProcess, StopEscalatesToKillForAProcessIgnoringTerm) {
  util::ChildProcess p({"/bin/sh", "-c", "trap '' TERM; echo ready; while true; do sleep 0.05; done"});
  ASSERT_EQ(p.read_line(2000ms).value_or(""), "ready");
  EXPECT_EQ(p.stop(SIGTERM, 200ms), 128 + SIGKILL);
  EXPECT_FALSE(p.running());
}

TEST(ChildProcess, ReadLineTimesOut) {
  util::ChildProcess p({"/bin/sleep", "5"});
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(p.read_line(100ms).has_value());
  EXPECT_LT(std::chrono::steady_clock::now() - start, 2s);
}

TEST(SafeName, IdsThatWouldLeaveTheirFolderAreRefused) {
  for (const std::string& good : std::vector<std::string>{"nao-7", "nao_12", "s20261215.1", "A"})
    EXPECT_TRUE(util::is_safe_name(good)) << good;
  for (const std::string& bad :
       std::vector<std::string>{"", ".", "..", "../x", "a/b", "a\\b", "nao 7", "x\n", std::string(65, 'a')}) {
    EXPECT_FALSE(util::is_safe_name(bad)) << bad;
  }
  EXPECT_THROW(util::require_safe_name("../../etc", "--robot", ""), util::InputError);
}

}  // namespace
}  // namespace naoloop
