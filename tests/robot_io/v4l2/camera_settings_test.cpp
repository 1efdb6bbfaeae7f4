// config/robots/cameras.yaml: the shipped file loads, and every bad value is named by its key.
#include "robot_io/v4l2/camera_settings.h"

#include <gtest/gtest.h>
#include <linux/videodev2.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "platform/util/input_error.h"

namespace naoloop::v4l2 {
namespace {

std::string error_of(const std::string& text) {
  const auto path =
      std::filesystem::temp_directory_path() / ("naoloop_cameras_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << text;
  std::string message;
  try {
    load_cameras_settings(path.string());
  } catch (const util::InputError& e) {
    message = e.what();
  }
  std::filesystem::remove(path);
  return message;
}

TEST(CameraSettings, TheShippedFileNamesTheNaoDevicesWithManualExposureAndWhiteBalance) {
  const auto settings =
      load_cameras_settings(std::string(NAOLOOP_SOURCE_DIR) + "/config/robots/cameras.yaml");
  EXPECT_EQ(settings.top.device, "/dev/video-top");
  EXPECT_EQ(settings.bottom.device, "/dev/video-bottom");
  EXPECT_EQ(settings.top.width_px, 640);
  EXPECT_DOUBLE_EQ(settings.bottom.rate_hz, 30.0);
  ASSERT_EQ(settings.top.controls.size(), 5u);
  // The automatic modes come first, whatever the order in the file.
  EXPECT_EQ(settings.top.controls[0].id, static_cast<std::uint32_t>(V4L2_CID_EXPOSURE_AUTO));
  EXPECT_EQ(settings.top.controls[0].value, V4L2_EXPOSURE_MANUAL);
  EXPECT_EQ(settings.top.controls[1].id, static_cast<std::uint32_t>(V4L2_CID_AUTO_WHITE_BALANCE));
}

TEST(CameraSettings, NamesTheKeyOfEveryBadValue) {
  EXPECT_NE(error_of("top: {width_px: 800, height_px: 600}\n").find("top.width_px"), std::string::npos);
  EXPECT_NE(error_of("bottom: {rate_hz: 0}\n").find("bottom.rate_hz"), std::string::npos);
  EXPECT_NE(error_of("top: {buffers: 1}\n").find("top.buffers"), std::string::npos);
  EXPECT_NE(error_of("top: {exposure: 3}\n").find("top.exposure"), std::string::npos);
  EXPECT_NE(error_of("top: {controls: {shutter: 3}}\n").find("top.controls.shutter"), std::string::npos);
  EXPECT_NE(error_of("top: {controls: {exposure_100us: 100}}\n").find("top.controls.exposure_100us"),
            std::string::npos);  // a manual exposure under the (default) automatic mode
  EXPECT_NE(error_of("top: {controls: {auto_white_balance: false, white_balance_temperature_k: 90}}\n")
                .find("top.controls.white_balance_temperature_k"),
            std::string::npos);
  EXPECT_NE(error_of("top: {device: /dev/video0}\nbottom: {device: /dev/video0}\n").find("bottom.device"),
            std::string::npos);
  EXPECT_NE(error_of("cameras: {}\n").find("cameras"), std::string::npos);
}

}  // namespace
}  // namespace naoloop::v4l2
