// The simulated robot's two cameras on DDS: a thread that renders, at a fixed rate, what each
// camera sees from its true pose (sim_camera.h: the marker board, or field_camera.h: the field) and
// publishes it.
//
// WRITES  naoloop/camera_image  (image QoS; robot_id's key, image_rate_hz per camera) on the writer
//                               it is given; top then bottom, both with the frame count as sequence
//                               number. A frame that cannot be rendered is said on stderr and skipped.
// PARAMETERS
//   robot_id, seed          the images' key; the render noise (seed x 1000003 + 2 x frame + camera)
//   image_*                 rate (> 0), resolution, encoding (yuv422 | bgr8 | jpeg)
//   log_name                starts its stderr lines ("naoloop-sensing", "naoloop fake-lola")
// The thread ends on stop() (its owner's, when the owner stops) or with the object.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "platform/dds/messages.h"
#include "platform/kinematics/nao_model.h"
#include "platform/kinematics/rigid_transform.h"
#include "robot/sensing/sim_camera.h"

namespace naoloop::sensing {

struct SimCameraStreamConfig {
  std::string robot_id;
  std::uint64_t seed = 1;
  double image_rate_hz = 5.0;
  int image_width_px = 640;
  int image_height_px = 480;
  std::string image_encoding = "yuv422";
  std::string log_name;
};

// The camera's true optical frame now, in the renderers' world (the feet frame for the board, the
// field frame for the field); called from the image thread.
using CameraPoseSource = std::function<kinematics::Transformd(kinematics::CameraId)>;

class SimCameraStream {
 public:
  // The marker board's cameras: loads both (throws on a bad encoding or camera file), then starts
  // the thread.
  SimCameraStream(dds::CameraImageWriter& writer, SimCameraStreamConfig config, CameraPoseSource camera_pose);
  // Any cameras (top, bottom) at config's resolution and encoding; starts the thread.
  SimCameraStream(dds::CameraImageWriter& writer, SimCameraStreamConfig config, CameraPoseSource camera_pose,
                  std::unique_ptr<CameraRenderer> top, std::unique_ptr<CameraRenderer> bottom);
  ~SimCameraStream();

  // Asks the thread to end after the frame it renders; returns at once.
  void stop() { stop_ = true; }

 private:
  void loop();

  dds::CameraImageWriter& writer_;
  const SimCameraStreamConfig config_;
  const CameraPoseSource camera_pose_;
  std::unique_ptr<CameraRenderer> top_;
  std::unique_ptr<CameraRenderer> bottom_;
  std::atomic<bool> stop_{false};
  std::thread thread_;  // last: it uses the members above
};

}  // namespace naoloop::sensing
