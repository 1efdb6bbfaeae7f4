// The settings of the robot's two cameras (config/robots/cameras.yaml): device, resolution, frame
// rate, buffers and controls per camera.
//
//   top:                                 # and bottom:, the same keys
//     device: /dev/video-top             # the NAO V6 names (udev links); default per camera
//     width_px: 640                      # 640 x 480 or 1280 x 960, YUYV
//     height_px: 480
//     rate_hz: 30                        # frames per second the device is asked for
//     buffers: 4                         # memory-mapped capture buffers (2..32)
//     timeout_ms: 1000                   # a frame not delivered in this time is reported
//     controls: {auto_exposure: false, exposure_100us: 100, gain: 32, ...}   (controls.h)
//
// Every key is checked (unknown keys rejected); errors are util::InputError naming the file and key.
#pragma once

#include <string>
#include <vector>

#include "robot_io/v4l2/controls.h"

namespace naoloop::v4l2 {

struct CameraSettings {
  std::string name;    // "top" | "bottom"
  std::string source;  // the file these came from ("" when built in code), for messages
  std::string device;
  int width_px = 640;
  int height_px = 480;
  double rate_hz = 30.0;
  int buffer_count = 4;
  int timeout_ms = 1000;
  std::vector<ControlValue> controls;  // in the order of known_controls()

  // The full name of a key for messages: "top.width_px".
  std::string key(const std::string& field) const { return name + "." + field; }
};

struct CamerasSettings {
  CameraSettings top;
  CameraSettings bottom;
};

// The defaults: /dev/video-top and /dev/video-bottom, 640 x 480 at 30 Hz, 4 buffers, no controls.
CameraSettings default_camera_settings(const std::string& name);

// The file's settings (a missing camera section keeps the defaults); throws util::InputError.
CamerasSettings load_cameras_settings(const std::string& path);

// config/robots/cameras.yaml of the config directory (util::config_dir).
std::string default_cameras_settings_path();

}  // namespace naoloop::v4l2
