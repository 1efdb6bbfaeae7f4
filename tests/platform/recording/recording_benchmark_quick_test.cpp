// The recording benchmark's --quick form, as CI runs it: it records the live streams over DDS
// without losing a reliable sample and prints the lines scripts read. The figures themselves are
// the benchmark's to print; only what holds on any machine is checked here: every line is there,
// and each compressed variant's file is smaller than the payload (the fast level by keeping the
// literals of the noisy camera images entropy coded: raw literals would give 1.0-1.1x).
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "support/process_helpers.h"

namespace naoloop {
namespace {

// The compression figure of the line that starts with `line_start`; -1 if there is no such line.
double compression_of(const std::string& output, const std::string& line_start) {
  const std::regex re(std::regex_replace(line_start, std::regex(R"([.^$|()\[\]{}*+?\\-])"), R"(\$&)") +
                      R"( +[0-9.]+ MB/s +\([0-9.]+x the plain file\) +compression ([0-9.]+)x)");
  std::smatch m;
  if (!std::regex_search(output, m, re)) return -1.0;
  return std::stod(m[1].str());
}

TEST(RecordingBenchmark, QuickRunLosesNoReliableSampleAndPrintsEveryLine) {
  const auto dir = test::fresh_dir("recording-benchmark");
  const auto result = test::run_command(
      {std::string(NAOLOOP_RECORDING_BENCHMARK), "--quick", "--domain", "167", "--dir", dir.string()},
      std::chrono::seconds(180));
  ASSERT_EQ(result.status, 0) << result.output;
  const std::string& out = result.output;
  EXPECT_NE(out.find("lost reliable samples: 0;"), std::string::npos) << out;
  EXPECT_NE(out.find("plain file (write + fsync):"), std::string::npos) << out;
  const double level_1 = compression_of(out, "MCAP, zstd level 1 chunks:");
  const double fast = compression_of(out, "MCAP, zstd level -50 chunks:");
  const double stored = compression_of(out, "MCAP, uncompressed chunks:");
  EXPECT_GT(level_1, 1.3) << out;
  EXPECT_GT(fast, 1.25) << out;
  EXPECT_GT(stored, 0.9) << out;
  EXPECT_LT(stored, 1.01) << out;
  EXPECT_NE(out.find("zstd level 1 alone, 2 threads:"), std::string::npos) << out;
  EXPECT_NE(out.find("zstd level -50 alone, 2 threads:"), std::string::npos) << out;
  EXPECT_NE(out.find("MB/s: MCAP with zstd level 1 has"), std::string::npos) << out;
  // Both data sets, side by side against zstd alone (the video only where opencv-doc is installed).
  EXPECT_NE(out.find("== the MCAP writer against zstd alone on the same chunks and threads"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("== offline, noisy frames (sigma 3 on luma):"), std::string::npos) << out;
  if (std::filesystem::exists("/usr/share/doc/opencv-doc/examples/data/vtest.avi")) {
    EXPECT_NE(out.find("== offline, video frames (vtest.avi):"), std::string::npos) << out;
    const auto video = out.find("== offline, video frames (vtest.avi):");
    const double video_level_1 =
        video == std::string::npos ? -1.0 : compression_of(out.substr(video), "MCAP, zstd level 1 chunks:");
    EXPECT_GT(video_level_1, 1.1) << out;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace naoloop
