// The capture code of the robot (common/robot_io/v4l2/capture.h) against the fake UVC camera: the ioctl
// sequence, format and rate negotiation, buffers, time stamps, controls and the errors of a device
// that is missing, busy, or not a capture device (the last also with the real system calls).
#include "robot_io/v4l2/capture.h"

#include <gtest/gtest.h>
#include <linux/videodev2.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "platform/util/input_error.h"
#include "robot_io/fakes/fake_uvc_camera.h"

namespace naoloop::v4l2 {
namespace {

using fakes::FakeCameraSpec;
using fakes::FakeControl;
using fakes::FakeUvcCamera;

const std::string kTop = "/dev/video-top";

CameraSettings top_settings() {
  CameraSettings settings = default_camera_settings("top");
  settings.source = "cameras.yaml";
  return settings;
}

std::vector<std::string> without_polls(const std::vector<std::string>& calls) {
  std::vector<std::string> out;
  std::copy_if(calls.begin(), calls.end(), std::back_inserter(out),
               [](const auto& c) { return c != "poll"; });
  return out;
}

// The message of the InputError `body` throws (fails the test when it throws nothing).
template <typename Body>
std::string input_error_of(Body body) {
  try {
    body();
  } catch (const util::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

TEST(V4l2Capture, OpensConfiguresStreamsAndClosesInTheKernelApiOrder) {
  FakeUvcCamera fake;
  fake.add_device(kTop);
  CameraSettings settings = top_settings();
  settings.controls = {{"auto_exposure", V4L2_CID_EXPOSURE_AUTO, V4L2_EXPOSURE_MANUAL},
                       {"exposure_100us", V4L2_CID_EXPOSURE_ABSOLUTE, 100}};
  {
    V4l2Camera camera(fake, settings);
    camera.start();
    ASSERT_TRUE(camera.next(1000).has_value());
    camera.stop();
  }
  const std::vector<std::string> expected = {"open",
                                             "VIDIOC_QUERYCAP",
                                             "VIDIOC_S_FMT",
                                             "VIDIOC_S_PARM",
                                             "VIDIOC_QUERYCTRL",
                                             "VIDIOC_S_CTRL",
                                             "VIDIOC_G_CTRL",  // auto exposure off first
                                             "VIDIOC_QUERYCTRL",
                                             "VIDIOC_S_CTRL",
                                             "VIDIOC_G_CTRL",  // then the manual exposure
                                             "VIDIOC_REQBUFS",
                                             "VIDIOC_QUERYBUF",
                                             "mmap",
                                             "VIDIOC_QUERYBUF",
                                             "mmap",
                                             "VIDIOC_QUERYBUF",
                                             "mmap",
                                             "VIDIOC_QUERYBUF",
                                             "mmap",
                                             "VIDIOC_QBUF",
                                             "VIDIOC_QBUF",
                                             "VIDIOC_QBUF",
                                             "VIDIOC_QBUF",
                                             "VIDIOC_STREAMON",
                                             "VIDIOC_DQBUF",
                                             "VIDIOC_QBUF",
                                             "VIDIOC_STREAMOFF",
                                             "VIDIOC_QBUF",
                                             "VIDIOC_QBUF",
                                             "VIDIOC_QBUF",
                                             "VIDIOC_QBUF",
                                             "munmap",
                                             "munmap",
                                             "munmap",
                                             "munmap",
                                             "VIDIOC_REQBUFS",
                                             "close"};
  EXPECT_EQ(without_polls(fake.calls(kTop)), expected);
  EXPECT_EQ(fake.open_descriptors(), 0);
  EXPECT_EQ(fake.mapped_buffers(), 0);
}

TEST(V4l2Capture, DeliversBothNaoResolutionsAsPackedYuyvWithTheDevicePattern) {
  for (const auto& [width, height] : std::vector<std::pair<int, int>>{{640, 480}, {1280, 960}}) {
    FakeUvcCamera fake;
    FakeCameraSpec spec;
    spec.padding_bytes_per_line = 64;  // rows padded by the driver: copied out packed
    fake.add_device(kTop, spec);
    CameraSettings settings = top_settings();
    settings.width_px = width;
    settings.height_px = height;
    V4l2Camera camera(fake, settings);
    EXPECT_EQ(camera.negotiated().driver, "uvcvideo");
    EXPECT_EQ(camera.negotiated().bytes_per_line, width * 2 + 64);
    EXPECT_DOUBLE_EQ(camera.negotiated().rate_hz, 30.0);
    camera.start();
    for (std::uint32_t n = 0; n < 3; ++n) {
      const auto frame = camera.next(1000);
      ASSERT_TRUE(frame.has_value());
      EXPECT_EQ(frame->width_px, width);
      EXPECT_EQ(frame->height_px, height);
      EXPECT_EQ(frame->sequence, n);
      EXPECT_EQ(frame->yuyv, FakeUvcCamera::test_pattern(width, height, n))
          << width << "x" << height << " #" << n;
    }
  }
}

TEST(V4l2Capture, StampsFramesAtTheirDriverTimeOnTheRobotClock) {
  FakeUvcCamera fake;
  fake.add_device(kTop);  // frames ready 8 ms after their start
  V4l2Camera camera(fake, top_settings());
  camera.start();
  std::int64_t previous_ns = 0;
  for (int n = 0; n < 5; ++n) {
    const auto frame = camera.next(1000);
    ASSERT_TRUE(frame.has_value());
    // The driver's stamp (start of frame, in microseconds), not the later dequeue time.
    EXPECT_NEAR(frame->monotonic_ns, fake.monotonic_ns() - 8000000, 1000);
    EXPECT_EQ(frame->stamp_ns, frame->monotonic_ns + FakeUvcCamera::kRealtimeOffsetNs);
    if (n > 0) {
      EXPECT_NEAR(frame->stamp_ns - previous_ns, 33333333, 1000);
    }
    previous_ns = frame->stamp_ns;
  }
}

TEST(V4l2Capture, CountsDroppedFramesFromSequenceGapsAndSkipsCorruptOnes) {
  FakeUvcCamera fake;
  fake.add_device(kTop);
  CameraSettings settings = top_settings();
  settings.buffer_count = 2;
  V4l2Camera camera(fake, settings);
  EXPECT_EQ(camera.negotiated().buffer_count, 2);
  camera.start();
  ASSERT_EQ(camera.next(1000)->sequence, 0u);
  fake.advance_ns(200000000);  // 6 frames due, 2 buffers queued: 4 dropped by the driver
  EXPECT_EQ(camera.next(1000)->sequence, 1u);
  EXPECT_EQ(camera.next(1000)->sequence, 2u);
  EXPECT_EQ(camera.next(1000)->sequence, 7u);
  EXPECT_EQ(camera.stats().dropped_frames, 4u);
  fake.corrupt_next(kTop, 1);
  const auto frame = camera.next(1000);
  ASSERT_TRUE(frame.has_value());
  EXPECT_EQ(camera.stats().corrupt_frames, 1u);
  EXPECT_EQ(camera.stats().frames, 5u);
}

TEST(V4l2Capture, TimesOutWhenTheCameraStopsDelivering) {
  FakeUvcCamera fake;
  fake.add_device(kTop);
  V4l2Camera camera(fake, top_settings());
  camera.start();
  ASSERT_TRUE(camera.next(1000).has_value());
  fake.set_stalled(kTop, true);
  const std::int64_t before_ns = fake.monotonic_ns();
  EXPECT_FALSE(camera.next(250).has_value());
  EXPECT_EQ(fake.monotonic_ns() - before_ns, 250000000);
  EXPECT_EQ(camera.stats().timeouts, 1u);
  fake.set_stalled(kTop, false);
  EXPECT_TRUE(camera.next(1000).has_value());
}

TEST(V4l2Capture, RestartsAfterStopWithEveryBufferQueuedAgain) {
  FakeUvcCamera fake;
  fake.add_device(kTop);
  V4l2Camera camera(fake, top_settings());
  camera.start();
  ASSERT_TRUE(camera.next(1000).has_value());
  camera.stop();
  camera.start();
  for (std::uint32_t n = 0; n < 6; ++n) EXPECT_EQ(camera.next(1000)->sequence, n);  // counts from 0 again
}

TEST(V4l2Capture, AppliesControlsAndRefusesValuesOutsideTheDeviceRangeNamingTheKey) {
  FakeUvcCamera fake;
  fake.add_device(kTop);
  CameraSettings settings = top_settings();
  settings.controls = {{"auto_exposure", V4L2_CID_EXPOSURE_AUTO, V4L2_EXPOSURE_MANUAL},
                       {"auto_white_balance", V4L2_CID_AUTO_WHITE_BALANCE, 0},
                       {"exposure_100us", V4L2_CID_EXPOSURE_ABSOLUTE, 250},
                       {"white_balance_temperature_k", V4L2_CID_WHITE_BALANCE_TEMPERATURE, 4500},
                       {"gain", V4L2_CID_GAIN, 64}};
  { V4l2Camera camera(fake, settings); }
  EXPECT_EQ(fake.control_value(kTop, V4L2_CID_EXPOSURE_AUTO), V4L2_EXPOSURE_MANUAL);
  EXPECT_EQ(fake.control_value(kTop, V4L2_CID_AUTO_WHITE_BALANCE), 0);
  EXPECT_EQ(fake.control_value(kTop, V4L2_CID_EXPOSURE_ABSOLUTE), 250);
  EXPECT_EQ(fake.control_value(kTop, V4L2_CID_WHITE_BALANCE_TEMPERATURE), 4500);
  EXPECT_EQ(fake.control_value(kTop, V4L2_CID_GAIN), 64);

  // The device would clamp 9000 K to 6500 K silently: refused with its range instead.
  settings.controls = {{"white_balance_temperature_k", V4L2_CID_WHITE_BALANCE_TEMPERATURE, 9000}};
  const std::string message = input_error_of([&] { V4l2Camera camera(fake, settings); });
  EXPECT_NE(message.find("cameras.yaml: top.controls.white_balance_temperature_k"), std::string::npos)
      << message;
  EXPECT_NE(message.find("[2500, 6500]"), std::string::npos) << message;
  EXPECT_EQ(fake.open_descriptors(), 0);

  // A control the device lacks.
  FakeUvcCamera plain;
  FakeCameraSpec spec;
  spec.controls.clear();
  plain.add_device(kTop, spec);
  settings.controls = {{"gain", V4L2_CID_GAIN, 64}};
  EXPECT_NE(input_error_of([&] {
              V4l2Camera camera(plain, settings);
            }).find("top.controls.gain: " + kTop + " has no such control"),
            std::string::npos);
}

TEST(V4l2Capture, RefusesASizeOrRateTheDeviceAdjustsNamingTheKey) {
  FakeUvcCamera fake;
  FakeCameraSpec spec;
  spec.sizes = {{640, 480}};  // no 1280 x 960: the driver answers with its nearest size
  spec.rates_hz = {15};
  fake.add_device(kTop, spec);
  CameraSettings settings = top_settings();
  settings.width_px = 1280;
  settings.height_px = 960;
  std::string message = input_error_of([&] { V4l2Camera camera(fake, settings); });
  EXPECT_NE(
      message.find(
          "cameras.yaml: top.width_px: 1280 x 960 is not a size of /dev/video-top (it offers 640 x 480"),
      std::string::npos)
      << message;
  settings.width_px = 640;
  settings.height_px = 480;
  message = input_error_of([&] { V4l2Camera camera(fake, settings); });
  EXPECT_NE(message.find("top.rate_hz"), std::string::npos) << message;
  EXPECT_NE(message.find("it offers 15"), std::string::npos) << message;
  EXPECT_EQ(fake.open_descriptors(), 0);
}

TEST(V4l2Capture, NamesAMissingBusyOrNonCaptureDeviceAndTheReason) {
  FakeUvcCamera fake;
  std::string message = input_error_of([&] { V4l2Camera camera(fake, top_settings()); });
  EXPECT_EQ(message, kTop + ": top camera: cannot open: no such device (No such file or directory)");

  fake.add_device(kTop);
  fake.set_busy(kTop, true);
  message = input_error_of([&] { V4l2Camera camera(fake, top_settings()); });
  EXPECT_NE(message.find(kTop + ": top camera: VIDIOC_S_FMT: the device is busy"), std::string::npos)
      << message;

  FakeUvcCamera metadata;
  FakeCameraSpec spec;
  spec.capture = false;  // the second node of a UVC camera: metadata only
  metadata.add_device(kTop, spec);
  message = input_error_of([&] { V4l2Camera camera(metadata, top_settings()); });
  EXPECT_NE(message.find("not a video capture device"), std::string::npos) << message;

  FakeUvcCamera file;
  file.add_non_v4l2(kTop);
  message = input_error_of([&] { V4l2Camera camera(file, top_settings()); });
  EXPECT_NE(message.find("VIDIOC_QUERYCAP: not a V4L2 device"), std::string::npos) << message;
  EXPECT_EQ(file.open_descriptors(), 0);
}

TEST(V4l2Capture, TheRealSystemCallsNameAMissingDeviceAndFilesThatAreNoCameras) {
  LibcDeviceIo io;
  CameraSettings settings = top_settings();
  settings.device = "/nonexistent/video-top";
  EXPECT_NE(input_error_of([&] {
              V4l2Camera camera(io, settings);
            }).find("/nonexistent/video-top: top camera: cannot open: no such device"),
            std::string::npos);
  const auto file =
      std::filesystem::temp_directory_path() / ("naoloop_v4l2_not_a_camera_" + std::to_string(::getpid()));
  std::ofstream(file) << "not a camera\n";
  for (const std::string& path : {std::string("/dev/null"), file.string()}) {
    settings.device = path;
    const std::string message = input_error_of([&] { V4l2Camera camera(io, settings); });
    EXPECT_NE(message.find(path + ": top camera: VIDIOC_QUERYCAP: not a V4L2 device"), std::string::npos)
        << message;
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace naoloop::v4l2
