// The view benchmark's --quick form, as CI runs it: it starts `naoloop view`, connects its
// clients and prints every line. The figures (latency, samples lost, the slow client's effect)
// are the benchmark's to print, not this test's to judge: they depend on the machine's load.
#include <gtest/gtest.h>

#include <string>

#include "support/process_helpers.h"

namespace naoloop {
namespace {

TEST(ViewBenchmark, QuickRunPrintsEveryTarget) {
  const auto result = test::run_command({std::string(NAOLOOP_VIEW_BENCHMARK), "--quick", "--domain", "224"},
                                        std::chrono::seconds(120));
  ASSERT_EQ(result.status, 0) << result.output;
  for (const char* line :
       {"1. joint states at 83.3 Hz, one client: added latency p50", "2. four clients on both cameras",
        "DDS samples lost:", "3. a client that never reads", "beside the client that never reads: p50"}) {
    EXPECT_NE(result.output.find(line), std::string::npos) << line << "\n" << result.output;
  }
}

}  // namespace
}  // namespace naoloop
