// The benchmarks' --quick forms, as CI runs them: `naoloop bench-loop` (physics sensing and the
// stability service against a raw Fast DDS round trip), `naoloop bench-team` (five naoloop-team
// processes per run, three methods, four losses) and `naoloop bench-dds` (the project's DDS path
// against raw Fast DDS, every message type, shared memory and UDP). These check the interface
// scripts read and the properties that hold on any machine (a team that hears everything agrees,
// the budget is never exceeded, percentiles are ordered); the figures are the benchmarks' to print.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace naoloop {
namespace {

namespace fs = std::filesystem;
const std::string kBin = NAOLOOP_BIN_DIR;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("naoloop-bench-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Runs a command line to the end, at most `limit_s` seconds; its exit code, output in `log`.
int run(const std::vector<std::string>& argv, int limit_s, const fs::path& log) {
  std::string command = "timeout -s INT " + std::to_string(limit_s) + " ";
  for (const auto& a : argv) command += "'" + a + "' ";
  command += "> '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

std::string text_of(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void expect_ordered_percentiles(const nlohmann::json& figures, const std::string& what) {
  ASSERT_TRUE(figures.is_object()) << what;
  const double p50 = figures.at("p50").get<double>();
  const double p99 = figures.at("p99").get<double>();
  const double max = figures.at("max").get<double>();
  EXPECT_GT(p50, 0.0) << what;
  EXPECT_LE(p50, p99) << what;
  EXPECT_LE(p99, max) << what;
}

bool is_png(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in && std::string(magic + 1, 3) == "PNG";
}

TEST(BenchmarkQuick, BenchLoopMeasuresTheLoopAndTheRawRoundTripInOneRun) {
  const fs::path dir = fresh_dir("loop");
  const fs::path out = dir / "loop.json";
  const int code =
      run({kBin + "/naoloop", "bench-loop", "--quick", "--json", out.string(), "--domain", "137"}, 120,
          dir / "log");
  ASSERT_EQ(code, 0) << text_of(dir / "log");
  std::ifstream in(out);
  ASSERT_TRUE(in) << "no JSON written\n" << text_of(dir / "log");
  const auto doc = nlohmann::json::parse(in);
  expect_ordered_percentiles(doc.at("raw_dds_round_trip_ms"), "raw round trip");
  expect_ordered_percentiles(doc.at("loop_latency_ms"), "loop latency");
  EXPECT_EQ(doc.at("raw_answered"), doc.at("raw_sent")) << "the echo answered every raw sample";
  // About 10 s at 83.3 Hz.
  const auto cycles = doc.at("cycles").get<std::int64_t>();
  EXPECT_GT(cycles, 600);
  EXPECT_LT(cycles, 1000);
  EXPECT_LE(doc.at("missed_cycles").get<std::int64_t>(), cycles);
  EXPECT_FALSE(doc.at("fell").get<bool>()) << "the robot walking in place fell";
  for (const char* key : {"p50", "p99", "max"})
    EXPECT_GT(doc.at("ratio_loop_to_raw").at(key).get<double>(), 0.0);
  fs::remove_all(dir);
}

TEST(BenchmarkQuick, BenchTeamWritesEveryMethodAtEveryLossAndAgreesWithoutLoss) {
  const fs::path dir = fresh_dir("team");
  const fs::path out = dir / "team.json";
  const fs::path plots = dir / "plots";
  const int code = run({kBin + "/naoloop", "bench-team", "--quick", "--json", out.string(), "--plots",
                        plots.string(), "--domain", "138"},
                       240, dir / "log");
  ASSERT_EQ(code, 0) << text_of(dir / "log");
  std::ifstream in(out);
  ASSERT_TRUE(in) << "no JSON written\n" << text_of(dir / "log");
  const auto doc = nlohmann::json::parse(in);
  const char* team_keys[] = {"valid_claims_rate",  "one_leader_rate",      "cycles_two_leaders",
                             "cycles_no_leader",   "longest_two_leader_s", "reconverge_p50_s",
                             "reconverge_p95_s",   "view_sync_rate",       "leader_view_sync",
                             "cycles_two_keepers", "messages_per_min",     "bytes_per_message",
                             "budget_exceeded"};
  for (const char* method : {"claims", "posts_roles", "auction"}) {
    const auto& by_loss = doc.at("methods").at(method).at("by_loss");
    for (const char* loss : {"0", "10", "30", "50"}) {
      const auto& m = by_loss.at(loss);
      const std::string what = std::string(method) + " at " + loss + " %";
      for (const char* key : team_keys) {
        EXPECT_TRUE(m.contains(key)) << what << " " << key;
        EXPECT_TRUE(m.at("ci95").contains(key)) << what << " ci95 " << key;
      }
      for (const char* rate :
           {"valid_claims_rate", "one_leader_rate", "view_sync_rate", "leader_view_sync"}) {
        EXPECT_GE(m.at(rate).get<double>(), 0.0) << what << " " << rate;
        EXPECT_LE(m.at(rate).get<double>(), 1.0) << what << " " << rate;
      }
      EXPECT_GE(m.at("flicker_per_min").get<double>(), 0.0) << what;
      const double budget = m.at("budget_used").get<double>();
      EXPECT_GT(budget, 0.0) << what << ": the robots sent nothing";
      EXPECT_LE(budget, 1.0) << what << ": the message budget was exceeded";
      EXPECT_EQ(m.at("budget_exceeded").get<double>(), 0.0) << what;
      EXPECT_EQ(m.at("cycles_two_keepers").get<double>(), 0.0) << what << ": two robots kept goal";
      EXPECT_GT(m.at("bytes_per_message").get<double>(), 0.0) << what;
      EXPECT_LE(m.at("bytes_per_message").get<double>(), 128.0) << what << ": over the league's 128 bytes";
    }
    // Robots that hear every message decide on the same information, so they agree in every cycle.
    const auto& lossless = by_loss.at("0");
    EXPECT_DOUBLE_EQ(lossless.at("sync_rate").get<double>(), 1.0) << method;
    EXPECT_EQ(lossless.at("cycles_two_leaders").get<double>(), 0.0) << method;
    // The robots learn a state change from the GameController's next packet (2 Hz): posts_roles and
    // auction may pass the cycles until then without a Leader; claims hands the claim over in time.
    EXPECT_LE(lossless.at("cycles_without_leader").get<std::int64_t>(),
              std::string(method) == "claims" ? 0 : 5)
        << method;
  }
  for (const char* picture :
       {"formation_ready.png", "formation_playing.png", "sync_vs_loss.png", "claims_timeline.png"}) {
    EXPECT_TRUE(is_png(plots / picture)) << picture;
  }
  fs::remove_all(dir);
}

// bench-dds: every message type over both transports, the project's path and raw Fast DDS each with
// ordered percentiles from samples that arrived, ratios that are the quotients of the figures, and
// the reliable topics delivering every latency sample.
TEST(BenchmarkQuick, BenchDdsMeasuresBothPathsForEveryTypeOverBothTransports) {
  const fs::path dir = fresh_dir("dds");
  const fs::path out = dir / "dds.json";
  const int code = run({kBin + "/naoloop", "bench-dds", "--quick", "--json", out.string(), "--domain", "200"},
                       120, dir / "log");
  ASSERT_EQ(code, 0) << text_of(dir / "log");
  const std::string log = text_of(dir / "log");
  std::ifstream in(out);
  ASSERT_TRUE(in) << "no JSON written\n" << log;
  const auto doc = nlohmann::json::parse(in);
  const auto& rows = doc.at("rows");
  ASSERT_TRUE(rows.is_array());
  const std::vector<std::string> types = {"joint_state",           "inertial_state",   "camera_image_640x480",
                                          "camera_image_1280x960", "marker_detection", "calibration_sample",
                                          "calibration_offsets"};
  const std::vector<std::string> reliable = {"marker_detection", "calibration_sample", "calibration_offsets"};
  std::set<std::pair<std::string, std::string>> seen;
  for (const auto& row : rows) {
    const std::string type = row.at("type").get<std::string>();
    const std::string transport = row.at("transport").get<std::string>();
    const std::string what = type + " over " + transport;
    EXPECT_TRUE(transport == "shm" || transport == "udp") << what;
    EXPECT_TRUE(seen.emplace(type, transport).second) << what << " twice";
    EXPECT_NE(std::find(types.begin(), types.end(), type), types.end()) << what;
    const bool is_reliable = std::find(reliable.begin(), reliable.end(), type) != reliable.end();
    const auto sent = row.at("sent").get<std::int64_t>();
    for (const char* path : {"project_received", "raw_received"}) {
      const auto received = row.at(path).get<std::int64_t>();
      EXPECT_LE(received, sent) << what << " " << path;
      if (is_reliable) {
        EXPECT_EQ(received, sent) << what << " " << path << ": a reliable topic lost latency samples";
      }
    }
    // A best-effort stream on a loaded machine may drop every sample of the short quick phase;
    // the figures are checked where samples arrived.
    if (row.at("project_received").get<std::int64_t>() == 0 ||
        row.at("raw_received").get<std::int64_t>() == 0) {
      EXPECT_FALSE(is_reliable) << what;
      continue;
    }
    expect_ordered_percentiles(row.at("project_us"), what + " project");
    expect_ordered_percentiles(row.at("raw_us"), what + " raw");
    const double project_p50 = row.at("project_us").at("p50").get<double>();
    const double raw_p50 = row.at("raw_us").at("p50").get<double>();
    const double project_p99 = row.at("project_us").at("p99").get<double>();
    const double raw_p99 = row.at("raw_us").at("p99").get<double>();
    EXPECT_NEAR(row.at("ratio_p50").get<double>(), project_p50 / raw_p50, 1e-9 * project_p50 / raw_p50)
        << what;
    EXPECT_NEAR(row.at("ratio_p99").get<double>(), project_p99 / raw_p99, 1e-9 * project_p99 / raw_p99)
        << what;
    const auto bytes = row.at("bytes").get<std::int64_t>();
    if (type == "camera_image_640x480") {
      EXPECT_GT(bytes, 640 * 480 * 2) << what;
    }
    if (type == "camera_image_1280x960") {
      EXPECT_GT(bytes, 1280 * 960 * 2) << what;
    }
    EXPECT_GT(bytes, 0) << what;
    for (const char* figure : {"project_msgs_s", "raw_msgs_s", "project_mb_s", "raw_mb_s"}) {
      EXPECT_GT(row.at("throughput").at(figure).get<double>(), 0.0) << what << " " << figure;
    }
  }
  EXPECT_EQ(seen.size(), types.size() * 2) << "one row per type and transport";
  EXPECT_NE(log.find("ratio"), std::string::npos) << "the table has its ratio columns";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace naoloop
