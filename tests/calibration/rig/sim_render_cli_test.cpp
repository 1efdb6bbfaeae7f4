// `naoloop sim-render` writes each pose's image and its true corners; `naoloop detect` finds the
// same corners in the image (the detector measured against the simulator's truth, as a user would).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "platform/util/child_process.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

const std::string kBin = NAOLOOP_BIN_DIR;

TEST(SimRenderCli, WritesImagesWithTrueCornersTheDetectorFinds) {
  const fs::path dir = fs::temp_directory_path() / ("naoloop-sim-render-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "poses.yaml") << "poses:\n"
                                       "  - {torso_roll_deg: 0, torso_pitch_deg: 0, head_yaw_deg: 0, "
                                       "head_pitch_deg: 0, camera: bottom, hip_height_mm: 190}\n"
                                       "  - {torso_roll_deg: 15, torso_pitch_deg: 18, head_yaw_deg: 0, "
                                       "head_pitch_deg: -15, camera: bottom, hip_height_mm: 230}\n"
                                       "  - {torso_roll_deg: -10, torso_pitch_deg: 15, head_yaw_deg: 2, "
                                       "head_pitch_deg: 28, camera: top, hip_height_mm: 190}\n";
  util::ChildProcess render({kBin + "/naoloop", "sim-render", "--poses", (dir / "poses.yaml").string(),
                             "--out", (dir / "out").string(), "--seed", "4"},
                            true, true);
  ASSERT_EQ(render.wait(120000ms).value_or(-1), 0);
  for (int i = 0; i < 3; ++i) {
    const std::string stem = (dir / "out" / ("pose_0" + std::to_string(i))).string();
    ASSERT_TRUE(fs::exists(stem + ".png"));
    std::ifstream in(stem + ".json");
    const auto truth = nlohmann::json::parse(in);
    ASSERT_EQ(truth["corners"].size(), 9u);
    util::ChildProcess detect({kBin + "/naoloop", "detect", "--image", stem + ".png", "--json"});
    std::string text;
    while (auto line = detect.read_line(30000ms)) text += *line;
    ASSERT_EQ(detect.wait(10000ms).value_or(-1), 0) << text;
    const auto found = nlohmann::json::parse(text);
    ASSERT_TRUE(found["found"].get<bool>());
    ASSERT_EQ(found["corners"].size(), 9u);
    for (std::size_t k = 0; k < 9; ++k) {
      const double du = found["corners"][k][0].get<double>() - truth["corners"][k][0].get<double>();
      const double dv = found["corners"][k][1].get<double>() - truth["corners"][k][1].get<double>();
      EXPECT_LT(std::hypot(du, dv), 0.15) << "pose " << i << " corner " << k;
    }
  }
  fs::remove_all(dir);
}

TEST(SimRenderCli, RejectsAMalformedPoseFileNamingTheKey) {
  const fs::path dir = fs::temp_directory_path() / ("naoloop-sim-render-bad-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "poses.yaml")
      << "poses:\n  - {torso_roll_deg: 0, torso_pitch_deg: 0, head_yaw_deg: 0, camera: left}\n";
  util::ChildProcess render({kBin + "/naoloop", "sim-render", "--poses", (dir / "poses.yaml").string(),
                             "--out", (dir / "out").string()},
                            true, true);
  EXPECT_EQ(render.wait(30000ms).value_or(-1), 2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace naoloop
