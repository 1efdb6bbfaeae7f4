#include "robot/sensing/sim_camera_stream.h"

#include <chrono>
#include <iostream>

#include "robot/sensing/wall_clock.h"

namespace naoloop::sensing {

SimCameraStream::SimCameraStream(dds::CameraImageWriter& writer, SimCameraStreamConfig config,
                                 CameraPoseSource camera_pose)
    : SimCameraStream(writer, config, std::move(camera_pose),
                      std::make_unique<SimCamera>("top", config.image_width_px, config.image_height_px,
                                                  image_encoding_from_name(config.image_encoding)),
                      std::make_unique<SimCamera>("bottom", config.image_width_px, config.image_height_px,
                                                  image_encoding_from_name(config.image_encoding))) {}

SimCameraStream::SimCameraStream(dds::CameraImageWriter& writer, SimCameraStreamConfig config,
                                 CameraPoseSource camera_pose, std::unique_ptr<CameraRenderer> top,
                                 std::unique_ptr<CameraRenderer> bottom)
    : writer_(writer),
      config_(std::move(config)),
      camera_pose_(std::move(camera_pose)),
      top_(std::move(top)),
      bottom_(std::move(bottom)),
      thread_([this] { loop(); }) {}

SimCameraStream::~SimCameraStream() {
  stop_ = true;
  thread_.join();
}

void SimCameraStream::loop() {
  using Clock = std::chrono::steady_clock;
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / config_.image_rate_hz));
  auto next = Clock::now();
  std::uint64_t frame = 0;
  while (!stop_) {
    for (auto camera : {kinematics::CameraId::kTop, kinematics::CameraId::kBottom}) {
      const kinematics::Transformd pose = camera_pose_(camera);
      const std::uint64_t stamp_ns = wall_clock_ns();
      const CameraRenderer& sim_camera = camera == kinematics::CameraId::kTop ? *top_ : *bottom_;
      EncodedImage image;
      try {
        image = sim_camera.render(
            pose, config_.seed * 1000003ULL + frame * 2 + (camera == kinematics::CameraId::kTop ? 0 : 1));
      } catch (const std::exception& e) {
        std::cerr << config_.log_name << ": cannot render the " << kinematics::camera_name(camera)
                  << " camera: " << e.what() << "\n";
        continue;
      }
      msg::CameraImage m;
      m.robot_id(config_.robot_id);
      m.camera(camera == kinematics::CameraId::kTop ? msg::CAMERA_TOP : msg::CAMERA_BOTTOM);
      m.stamp_ns(stamp_ns);
      m.sequence_number(frame);
      m.width_px(static_cast<std::uint32_t>(image.width_px));
      m.height_px(static_cast<std::uint32_t>(image.height_px));
      m.format(image.encoding == ImageEncoding::kYuv422 ? msg::PIXEL_YUV422
               : image.encoding == ImageEncoding::kBgr8 ? msg::PIXEL_BGR8
                                                        : msg::PIXEL_JPEG);
      m.data(std::move(image.bytes));
      writer_.write(m);
    }
    ++frame;
    next += period;
    std::this_thread::sleep_until(next);
    if (Clock::now() - next > 5 * period) next = Clock::now();
  }
}

}  // namespace naoloop::sensing
