#include "robot/sensing/v4l2_cameras.h"

#include <iostream>

namespace naoloop::sensing {

V4l2Cameras::V4l2Cameras(const std::string& settings_path, const std::string& robot_id, v4l2::DeviceIo* io)
    : robot_id_(robot_id), io_(io != nullptr ? *io : libc_io_) {
  const auto settings = v4l2::load_cameras_settings(
      settings_path.empty() ? v4l2::default_cameras_settings_path() : settings_path);
  top_ = std::make_unique<v4l2::V4l2Camera>(io_, settings.top);
  bottom_ = std::make_unique<v4l2::V4l2Camera>(io_, settings.bottom);
  for (const auto* camera : {top_.get(), bottom_.get()}) {
    const auto& n = camera->negotiated();
    std::cerr << "naoloop-sensing: " << camera->settings().name << " camera " << camera->settings().device
              << " (" << n.card << ", " << n.driver << "): YUYV " << n.width_px << " x " << n.height_px
              << " at " << n.rate_hz << " Hz, " << n.buffer_count << " buffers\n";
  }
}

V4l2Cameras::~V4l2Cameras() { stop(); }

void V4l2Cameras::start(Publish publish) {
  publish_ = std::move(publish);
  top_->start();
  bottom_->start();
  top_thread_ = std::thread([this] { capture_loop(*top_, msg::CAMERA_TOP); });
  bottom_thread_ = std::thread([this] { capture_loop(*bottom_, msg::CAMERA_BOTTOM); });
}

void V4l2Cameras::stop() {
  stop_ = true;
  if (top_thread_.joinable()) top_thread_.join();
  if (bottom_thread_.joinable()) bottom_thread_.join();
}

std::string V4l2Cameras::failure() const {
  std::lock_guard<std::mutex> lock(failure_mutex_);
  return failure_;
}

void V4l2Cameras::capture_loop(v4l2::V4l2Camera& camera, msg::CameraId id) {
  constexpr int kPollMs = 100;  // how soon a stop is seen
  const int timeout_ms = camera.settings().timeout_ms;
  int silent_ms = 0;
  bool reported = false;
  try {
    while (!stop_) {
      auto frame = camera.next(kPollMs);
      if (!frame) {
        silent_ms += kPollMs;
        if (silent_ms >= timeout_ms && !reported) {
          std::cerr << "naoloop-sensing: no frame from " << camera.settings().device << " for " << silent_ms
                    << " ms\n";
          reported = true;
        }
        continue;
      }
      if (reported)
        std::cerr << "naoloop-sensing: " << camera.settings().device << " delivers frames again\n";
      silent_ms = 0;
      reported = false;
      msg::CameraImage image;
      image.robot_id(robot_id_);
      image.camera(id);
      image.stamp_ns(static_cast<std::uint64_t>(frame->stamp_ns));
      image.sequence_number(frame->sequence);
      image.width_px(static_cast<std::uint32_t>(frame->width_px));
      image.height_px(static_cast<std::uint32_t>(frame->height_px));
      image.format(msg::PIXEL_YUV422);
      image.data(std::move(frame->yuyv));
      publish_(image);
    }
    camera.stop();
  } catch (const std::exception& e) {
    std::cerr << "naoloop-sensing: " << e.what() << "\n";
    std::lock_guard<std::mutex> lock(failure_mutex_);
    if (failure_.empty()) failure_ = e.what();
  }
}

}  // namespace naoloop::sensing
