// Two stations on one domain: a station's solver stores and solves only the sessions its own front
// end commanded (the station id every command and sample carries); another station's solver on the
// same domain ignores them, and the front end takes only its own station's result (real processes).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "platform/util/child_process.h"
#include "support/process_helpers.h"

namespace naoloop {
namespace {

using test::read_text;

using namespace std::chrono_literals;
namespace fs = std::filesystem;

const std::string kBin = NAOLOOP_BIN_DIR;

TEST(StationOwnership, AnotherStationsSolverOnTheDomainNeitherStoresNorSolvesTheSession) {
  const fs::path dir = test::fresh_dir("ownership");
  const std::string domain = "124";
  // The other station's solver, already running when the demo's station starts its session.
  util::ChildProcess other(
      {"/bin/sh", "-c",
       "exec '" + kBin + "/naoloop-calibration-solver' --station-id other-station --station-dir '" +
           (dir / "other").string() + "' --domain " + domain + " 2>'" + (dir / "other.log").string() + "'"},
      false);
  const std::string json_path = (dir / "demo.json").string();
  util::ChildProcess demo({"/bin/sh", "-c",
                           "exec '" + kBin + "/naoloop' demo --domain " + domain + " --seed 2 --work-dir '" +
                               (dir / "work").string() + "' --json '" + json_path + "' 2>&1"});
  std::string log;
  while (auto line = demo.read_line(300000ms)) log += *line + "\n";
  const auto status = demo.wait(10000ms);
  ASSERT_TRUE(status.has_value()) << log;
  std::this_thread::sleep_for(1000ms);  // a FINISH the other solver took would be solving by now
  EXPECT_EQ(other.stop(), 0);
  const std::string other_log = read_text(dir / "other.log");
  ASSERT_TRUE(fs::exists(json_path)) << log;
  EXPECT_TRUE(nlohmann::json::parse(read_text(json_path))["samples"].get<int>() > 0) << log;
  EXPECT_FALSE(fs::exists(dir / "other" / "sessions" / "nao-1")) << "the other station stored the session\n"
                                                                 << other_log;
  EXPECT_EQ(other_log.find("solving"), std::string::npos) << other_log;
  EXPECT_NE(other_log.find("ignoring session"), std::string::npos) << other_log;
  EXPECT_NE(other_log.find("'demo-station'"), std::string::npos) << other_log;
  // The demo's own station solved it, and its result (not another station's) was applied.
  EXPECT_EQ(*status, 0) << log;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace naoloop
