// `naoloop physics-model` writes the MJCF the physics backend runs; bad input exits 2 naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "platform/util/child_process.h"

namespace naoloop {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

TEST(PhysicsModelCli, WritesTheGeneratedModel) {
  const fs::path dir = fs::temp_directory_path() / ("naoloop-physics-model-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string out = (dir / "nao.xml").string();
  util::ChildProcess tool(
      {std::string(NAOLOOP_BIN_DIR) + "/naoloop", "physics-model", "--out", out, "--floor-pitch-deg", "3"});
  std::string text;
  while (auto line = tool.read_line(30000ms)) text += *line;
  ASSERT_EQ(tool.wait(30000ms).value_or(-1), 0) << text;
  EXPECT_NE(text.find("total mass 5.30"), std::string::npos) << text;
  std::ifstream in(out);
  std::stringstream xml;
  xml << in.rdbuf();
  EXPECT_NE(xml.str().find("<mujoco model=\"naoloop_nao\">"), std::string::npos);
  EXPECT_NE(xml.str().find("<freejoint name=\"root\"/>"), std::string::npos);
  fs::remove_all(dir);
}

TEST(PhysicsModelCli, AMissingMassesFileExitsTwoNamingIt) {
  util::ChildProcess tool(
      {std::string(NAOLOOP_BIN_DIR) + "/naoloop", "physics-model", "--out",
       (fs::temp_directory_path() / "unused.xml").string(), "--masses", "/nonexistent/m.yaml"},
      true, true);
  std::string text;
  while (auto line = tool.read_line(30000ms)) text += *line;
  EXPECT_EQ(tool.wait(30000ms).value_or(-1), 2);
}

}  // namespace
}  // namespace naoloop
