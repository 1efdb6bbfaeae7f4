// The robot's two cameras through V4L2 (common/robot_io/v4l2), published as the camera image type the
// simulated cameras publish (msg::CameraImage, YUYV = PIXEL_YUV422), so the marker detection needs
// no change: one thread per camera, every frame the device delivers (rate_hz of cameras.yaml),
// stamped with its capture time on the robot clock and numbered with the driver's sequence.
//
// The devices are opened and configured in the constructor, before any DDS entity exists: a
// missing, busy or non-capture device (or a setting it refuses) is a util::InputError naming the
// device or the key (exit 2). A camera that delivers nothing for its timeout_ms is reported on
// stderr (and again when it recovers); a device error while streaming (EIO, unplugged) ends the
// capture of that camera and failure() says why (the service then exits 1).
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "platform/dds/messages.h"
#include "robot_io/v4l2/capture.h"

namespace naoloop::sensing {

class V4l2Cameras {
 public:
  using Publish = std::function<void(msg::CameraImage&)>;

  // `settings_path`: cameras.yaml ("" = config/robots/cameras.yaml). `io`: the system calls (nullptr:
  // the real ones; tests pass a fake camera, which must outlive this object).
  V4l2Cameras(const std::string& settings_path, const std::string& robot_id, v4l2::DeviceIo* io = nullptr);
  ~V4l2Cameras();
  V4l2Cameras(const V4l2Cameras&) = delete;
  V4l2Cameras& operator=(const V4l2Cameras&) = delete;

  // Starts streaming; `publish` is called from the capture threads.
  void start(Publish publish);
  void stop();
  // Why a camera stopped capturing ("" while both run).
  std::string failure() const;

 private:
  void capture_loop(v4l2::V4l2Camera& camera, msg::CameraId id);

  std::string robot_id_;
  v4l2::LibcDeviceIo libc_io_;
  v4l2::DeviceIo& io_;
  std::unique_ptr<v4l2::V4l2Camera> top_;
  std::unique_ptr<v4l2::V4l2Camera> bottom_;
  Publish publish_;
  std::atomic<bool> stop_{false};
  mutable std::mutex failure_mutex_;
  std::string failure_;
  std::thread top_thread_;
  std::thread bottom_thread_;
};

}  // namespace naoloop::sensing
