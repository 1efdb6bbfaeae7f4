#include "calibration/marker_detection/marker_detection_app.h"

#include <chrono>
#include <iostream>
#include <stdexcept>

#include "calibration/vision/board.h"
#include "calibration/wire/camera_codec.h"

namespace naoloop::marker_detection {
namespace {

camera::Checkerboard load_board(const std::string& file) {
  return camera::load_checkerboard(file.empty() ? camera::default_board_path() : file);
}

}  // namespace

MarkerDetectionApp::MarkerDetectionApp(const dds::DdsOptions& dds_options,
                                       const MarkerDetectionConfig& config)
    : config_(config),
      detector_([&] {
        const auto board = load_board(config.board_file);
        return vision::MarkerDetector(board.pattern(), vision::detector_settings_for(board));
      }()),
      participant_(dds_options, "marker_detection" + (config.robot_id.empty() ? "" : "/" + config.robot_id)),
      writer_(participant_, dds::topics::kMarkerDetection),
      reader_(participant_, dds::topics::kCameraImage,
              [this](const msg::CameraImage& image, const auto&) { on_image(image); }) {}

MarkerDetectionApp::~MarkerDetectionApp() = default;

void MarkerDetectionApp::on_image(const msg::CameraImage& image) {
  if (!config_.robot_id.empty() && image.robot_id() != config_.robot_id) return;
  std::lock_guard<std::mutex> lock(mutex_);
  pending_[{image.robot_id(), static_cast<int>(image.camera())}] = image;
  wake_.notify_one();
}

void MarkerDetectionApp::run() {
  std::cerr << "naoloop-marker-detection: waiting for camera images\n";
  const auto processed = detect_until_stopped();
  std::cerr << "naoloop-marker-detection: stopped after " << processed << " images\n";
}

void MarkerDetectionApp::stop() {
  stop_.request();
  wake_.notify_all();
}

std::uint64_t MarkerDetectionApp::detect_until_stopped() {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  std::uint64_t processed = 0;
  while (!stop_.requested()) {
    if (config_.duration_s > 0.0 && Clock::now() - start >= std::chrono::duration<double>(config_.duration_s))
      break;
    msg::CameraImage image;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait_for(lock, std::chrono::milliseconds(50), [this] { return !pending_.empty(); });
      if (pending_.empty()) continue;
      // The oldest of the newest frames first, so no robot or camera starves.
      auto oldest = pending_.begin();
      for (auto it = pending_.begin(); it != pending_.end(); ++it) {
        if (it->second.stamp_ns() < oldest->second.stamp_ns()) oldest = it;
      }
      image = std::move(oldest->second);
      pending_.erase(oldest);
    }
    msg::MarkerDetection out;
    out.robot_id(image.robot_id());
    out.camera(image.camera());
    out.image_stamp_ns(image.stamp_ns());
    out.image_sequence_number(image.sequence_number());
    out.width_px(image.width_px());
    out.height_px(image.height_px());
    try {
      const vision::Detection detection = detector_.detect(wire::decode_image(image));
      out.found(detection.found);
      out.quality(detection.quality);
      std::vector<msg::MarkerCorner> corners;
      for (std::size_t id = 0; id < detection.corners.size(); ++id) {
        msg::MarkerCorner c;
        c.id(static_cast<std::uint32_t>(id));
        c.u_px(detection.corners[id].x);
        c.v_px(detection.corners[id].y);
        corners.push_back(c);
      }
      out.corners(corners);
    } catch (const std::exception& e) {
      std::cerr << "naoloop-marker-detection: image " << image.sequence_number() << " of " << image.robot_id()
                << ": " << e.what() << "\n";
      out.found(false);
      out.quality(0.0);
    }
    writer_.write(out);
    ++processed;
  }
  return processed;
}

}  // namespace naoloop::marker_detection
