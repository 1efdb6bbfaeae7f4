// The sensing service's V4L2 cameras (services/robot/sensing/v4l2_cameras.h) over the fake UVC camera: both
// cameras published as the camera image type the marker detection reads (no DDS: the publish
// callback collects the messages).
#include "robot/sensing/v4l2_cameras.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "platform/util/input_error.h"
#include "robot_io/fakes/fake_uvc_camera.h"

namespace naoloop::sensing {
namespace {

TEST(V4l2Cameras, PublishesBothCamerasAsYuyvCameraImagesWithDriverSequenceAndStamp) {
  fakes::FakeUvcCamera fake;
  fake.add_device("/dev/video-top");
  fake.add_device("/dev/video-bottom");
  const auto settings =
      std::filesystem::temp_directory_path() / ("naoloop_v4l2_cameras_" + std::to_string(::getpid()));
  std::ofstream(settings) << "bottom: {width_px: 1280, height_px: 960}\n";
  std::mutex mutex;
  std::condition_variable enough;
  std::map<msg::CameraId, std::vector<msg::CameraImage>> images;
  {
    V4l2Cameras cameras(settings.string(), "nao-190", &fake);
    cameras.start([&](msg::CameraImage& image) {
      std::lock_guard<std::mutex> lock(mutex);
      if (images[image.camera()].size() < 3) images[image.camera()].push_back(image);
      enough.notify_all();
    });
    std::unique_lock<std::mutex> lock(mutex);
    ASSERT_TRUE(enough.wait_for(lock, std::chrono::seconds(10), [&] {
      return images[msg::CAMERA_TOP].size() == 3 && images[msg::CAMERA_BOTTOM].size() == 3;
    }));
    lock.unlock();
    cameras.stop();
    EXPECT_EQ(cameras.failure(), "");
  }
  std::filesystem::remove(settings);
  for (const auto& [camera, list] : images) {
    const std::uint32_t width = camera == msg::CAMERA_TOP ? 640 : 1280;
    const std::uint32_t height = camera == msg::CAMERA_TOP ? 480 : 960;
    for (std::size_t n = 0; n < list.size(); ++n) {
      const auto& image = list[n];
      EXPECT_EQ(image.robot_id(), "nao-190");
      EXPECT_EQ(image.format(), msg::PIXEL_YUV422);
      EXPECT_EQ(image.width_px(), width);
      EXPECT_EQ(image.height_px(), height);
      EXPECT_EQ(image.sequence_number(), n);
      EXPECT_EQ(image.data(),
                fakes::FakeUvcCamera::test_pattern(width, height, static_cast<std::uint32_t>(n)));
      EXPECT_GT(image.stamp_ns(), static_cast<std::uint64_t>(fakes::FakeUvcCamera::kRealtimeOffsetNs));
    }
  }
  EXPECT_EQ(fake.open_descriptors(), 0);
  EXPECT_EQ(fake.mapped_buffers(), 0);
}

TEST(V4l2Cameras, ABusyBottomCameraIsAnInputErrorAndTheTopOneIsClosed) {
  fakes::FakeUvcCamera fake;
  fake.add_device("/dev/video-top");
  fake.add_device("/dev/video-bottom");
  fake.set_busy("/dev/video-bottom", true);
  const auto settings =
      std::filesystem::temp_directory_path() / ("naoloop_v4l2_busy_" + std::to_string(::getpid()));
  std::ofstream(settings) << "";
  try {
    V4l2Cameras cameras(settings.string(), "nao-190", &fake);
    ADD_FAILURE() << "a busy camera was opened";
  } catch (const util::InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("/dev/video-bottom: bottom camera: VIDIOC_S_FMT: the device is busy"),
        std::string::npos)
        << e.what();
  }
  std::filesystem::remove(settings);
  EXPECT_EQ(fake.open_descriptors(), 0);
  EXPECT_EQ(fake.mapped_buffers(), 0);
}

}  // namespace
}  // namespace naoloop::sensing
