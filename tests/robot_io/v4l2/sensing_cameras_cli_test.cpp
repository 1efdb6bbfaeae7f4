// naoloop-sensing --cameras v4l2 as a real process: a device that is missing, or a file that is no
// camera, ends it with exit 2 and a message naming the device and the reason, before it joins DDS
// (domain 190 should it start a participant all the same).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace naoloop {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code = -1;
  std::string stderr_text;
};

class SensingCameras : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("naoloop_sensing_cameras_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs naoloop-sensing with `args` (stderr captured); it must end by itself within 20 s.
  Outcome run(const std::string& args) {
    const fs::path err = dir_ / "stderr.txt";
    const std::string command = "timeout 20 " + std::string(NAOLOOP_BIN_DIR) +
                                "/naoloop-sensing --robot nao-190 --domain 190 --duration-s 3 " + args +
                                " 2> " + err.string() + " > /dev/null";
    const int status = std::system(command.c_str());
    Outcome out;
    out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(err);
    std::stringstream text;
    text << in.rdbuf();
    out.stderr_text = text.str();
    return out;
  }

  std::string settings(const std::string& top_device) {
    const fs::path path = dir_ / "cameras.yaml";
    std::ofstream(path) << "top: {device: " << top_device
                        << "}\nbottom: {device: " << (dir_ / "video-bottom").string() << "}\n";
    return path.string();
  }

  fs::path dir_;
};

TEST_F(SensingCameras, AMissingDeviceExits2NamingTheDevice) {
  const std::string device = (dir_ / "video-top").string();
  const auto out = run("--cameras v4l2 --cameras-config " + settings(device));
  EXPECT_EQ(out.exit_code, 2) << out.stderr_text;
  EXPECT_NE(out.stderr_text.find(device + ": top camera: cannot open: no such device"), std::string::npos)
      << out.stderr_text;
  EXPECT_EQ(out.stderr_text.find("publishing"), std::string::npos) << out.stderr_text;
}

// On a NAO the cameras come with the LoLA backend: behind a fake LoLA socket (the generated standing
// robot), a missing camera still ends the service with exit 2 naming the device.
TEST_F(SensingCameras, TheLolaBackendOpensTheCamerasAndAMissingOneExits2NamingIt) {
  const std::string device = (dir_ / "video-top").string();
  const fs::path socket = dir_ / "robocup";
  const fs::path err = dir_ / "stderr.txt";
  const std::string bin = NAOLOOP_BIN_DIR;
  const std::string script = "timeout 15 " + bin + "/naoloop fake-lola --socket " + socket.string() +
                             " --duration-s 10 --domain 190 > /dev/null 2>&1 & fake=$!; timeout 20 " + bin +
                             "/naoloop-sensing --backend lola --lola-socket " + socket.string() +
                             " --domain 190 --duration-s 3 --cameras v4l2 --cameras-config " +
                             settings(device) + " 2> " + err.string() +
                             " > /dev/null; rc=$?; kill $fake 2> /dev/null; wait $fake; exit $rc";
  const int status = std::system(("bash -c '" + script + "'").c_str());
  ASSERT_TRUE(WIFEXITED(status));
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(WEXITSTATUS(status), 2) << text.str();
  EXPECT_NE(text.str().find(device + ": top camera: cannot open: no such device"), std::string::npos)
      << text.str();
}

TEST_F(SensingCameras, TheDefaultSettingsNameTheNaoDevice) {
  if (fs::exists("/dev/video-top")) GTEST_SKIP() << "this machine has a /dev/video-top";
  const auto out = run("--cameras v4l2");
  EXPECT_EQ(out.exit_code, 2) << out.stderr_text;
  EXPECT_NE(out.stderr_text.find("/dev/video-top: top camera: cannot open: no such device"),
            std::string::npos)
      << out.stderr_text;
}

TEST_F(SensingCameras, AFileThatIsNoCameraExits2SayingSo) {
  const fs::path file = dir_ / "regular-file";
  std::ofstream(file) << "no camera\n";
  for (const std::string& device : {std::string("/dev/null"), file.string()}) {
    const auto out = run("--cameras v4l2 --cameras-config " + settings(device));
    EXPECT_EQ(out.exit_code, 2) << device << ": " << out.stderr_text;
    EXPECT_NE(out.stderr_text.find(device + ": top camera: VIDIOC_QUERYCAP: not a V4L2 device"),
              std::string::npos)
        << out.stderr_text;
  }
}

TEST_F(SensingCameras, BadSettingsExit2NamingTheKey) {
  const fs::path path = dir_ / "bad.yaml";
  std::ofstream(path) << "top: {width_px: 800, height_px: 600}\n";
  auto out = run("--cameras v4l2 --cameras-config " + path.string());
  EXPECT_EQ(out.exit_code, 2) << out.stderr_text;
  EXPECT_NE(out.stderr_text.find(path.string() + ": top.width_px"), std::string::npos) << out.stderr_text;
  out = run("--cameras-config " + path.string());  // settings of cameras that are not used
  EXPECT_EQ(out.exit_code, 2) << out.stderr_text;
  EXPECT_NE(out.stderr_text.find("--cameras-config"), std::string::npos) << out.stderr_text;
  out = run("--cameras v4l2 --image-width 320");  // the rendered images' settings
  EXPECT_EQ(out.exit_code, 2) << out.stderr_text;
  EXPECT_NE(out.stderr_text.find("--image-width: only with --cameras sim"), std::string::npos)
      << out.stderr_text;
}

}  // namespace
}  // namespace naoloop
