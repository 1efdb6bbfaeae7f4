// One V4L2 camera, captured with memory-mapped streaming I/O (the kernel API of
// <linux/videodev2.h>), as the NAO V6's two UVC cameras deliver: YUYV at 640 x 480 or 1280 x 960.
//
// Opening (the constructor), in this order:
//   open(O_RDWR | O_NONBLOCK)   VIDIOC_QUERYCAP      video capture and streaming I/O required
//   VIDIOC_S_FMT  YUYV, width x height; the driver may adjust the size: a different answer is an error
//   VIDIOC_S_PARM 1 / rate_hz; the driver picks its nearest interval: more than 1 % off is an error
//   VIDIOC_QUERYCTRL + VIDIOC_S_CTRL + VIDIOC_G_CTRL per control (automatic modes first)
//   VIDIOC_REQBUFS (MMAP, buffer_count; the driver may give fewer, at least 2)
//   VIDIOC_QUERYBUF + mmap per buffer, VIDIOC_QBUF each
// start(): VIDIOC_STREAMON. next(): poll (timeout) + VIDIOC_DQBUF, copy out, VIDIOC_QBUF again.
// stop() / destructor: VIDIOC_STREAMOFF, munmap, VIDIOC_REQBUFS 0, close.
//
// Errors: a device that cannot be used as configured (missing, busy, not a capture device, a size,
// rate or control it refuses) is a util::InputError naming the device (or the settings key) and the
// reason, so a service exits 2; a failure while streaming (EIO, a removed device) is a
// std::runtime_error naming the device.
//
// Time stamps: the driver stamps each buffer on CLOCK_MONOTONIC (V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC;
// UVC: the start of the frame). Frame::stamp_ns is that instant on the robot clock the sensing
// service stamps every sample with (CLOCK_REALTIME, std::chrono::system_clock), converted with the
// offset between the two clocks read at the dequeue. A buffer without a monotonic stamp gets the
// dequeue time (and counts in Stats::unstamped_frames).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "robot_io/v4l2/camera_settings.h"
#include "robot_io/v4l2/device_io.h"

namespace naoloop::v4l2 {

struct Frame {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> yuyv;  // width_px * 2 bytes per row, rows packed
  std::uint32_t sequence = 0;      // the driver's frame counter (gaps: frames dropped)
  std::int64_t monotonic_ns = 0;   // the driver's stamp, CLOCK_MONOTONIC
  std::int64_t stamp_ns = 0;       // the same instant on the robot clock (CLOCK_REALTIME)
};

// What the driver agreed to.
struct Negotiated {
  std::string driver;
  std::string card;
  int width_px = 0;
  int height_px = 0;
  int bytes_per_line = 0;
  int image_bytes = 0;
  double rate_hz = 0.0;
  int buffer_count = 0;
};

struct Stats {
  std::uint64_t frames = 0;
  std::uint64_t dropped_frames = 0;    // sequence gaps
  std::uint64_t corrupt_frames = 0;    // V4L2_BUF_FLAG_ERROR or short buffers, skipped
  std::uint64_t unstamped_frames = 0;  // no monotonic driver stamp
  std::uint64_t timeouts = 0;
};

class V4l2Camera {
 public:
  // Opens and configures the device (see above); `io` must outlive the camera.
  V4l2Camera(DeviceIo& io, const CameraSettings& settings);
  ~V4l2Camera();
  V4l2Camera(const V4l2Camera&) = delete;
  V4l2Camera& operator=(const V4l2Camera&) = delete;

  void start();
  void stop();
  // The next frame, or nullopt when none arrived within `timeout_ms` (counted in Stats::timeouts).
  std::optional<Frame> next(int timeout_ms);

  const Negotiated& negotiated() const { return negotiated_; }
  const Stats& stats() const { return stats_; }
  const CameraSettings& settings() const { return settings_; }

 private:
  struct Buffer {
    void* start = nullptr;
    std::size_t length = 0;
  };

  int xioctl(unsigned long request, void* arg);
  [[noreturn]] void fail_unusable(const std::string& what, int error) const;
  [[noreturn]] void fail_streaming(const std::string& what, int error) const;
  void check_capabilities();
  void set_format();
  void set_rate();
  void set_controls();
  void map_buffers();
  void release();
  Frame copy_out(std::uint32_t index, std::uint32_t sequence, std::int64_t monotonic_ns);

  DeviceIo& io_;
  CameraSettings settings_;
  int fd_ = -1;
  bool streaming_ = false;
  std::vector<Buffer> buffers_;
  Negotiated negotiated_;
  Stats stats_;
  std::optional<std::uint32_t> last_sequence_;
};

}  // namespace naoloop::v4l2
