#include "robot_io/v4l2/controls.h"

#include <linux/videodev2.h>

namespace naoloop::v4l2 {

const std::vector<ControlInfo>& known_controls() {
  static const std::vector<ControlInfo> controls = {
      {"auto_exposure", V4L2_CID_EXPOSURE_AUTO, 0, 1, true, "", ""},
      {"auto_white_balance", V4L2_CID_AUTO_WHITE_BALANCE, 0, 1, true, "", ""},
      {"exposure_100us", V4L2_CID_EXPOSURE_ABSOLUTE, 1, 100000, false, "auto_exposure", "x 100 us"},
      {"white_balance_temperature_k", V4L2_CID_WHITE_BALANCE_TEMPERATURE, 1000, 15000, false,
       "auto_white_balance", "K"},
      {"gain", V4L2_CID_GAIN, 0, 65535, false, "", ""},
      {"brightness", V4L2_CID_BRIGHTNESS, -1024, 1024, false, "", ""},
      {"contrast", V4L2_CID_CONTRAST, 0, 1024, false, "", ""},
      {"saturation", V4L2_CID_SATURATION, 0, 1024, false, "", ""},
      {"hue", V4L2_CID_HUE, -180, 180, false, "", "deg"},
      {"sharpness", V4L2_CID_SHARPNESS, 0, 1024, false, "", ""},
  };
  return controls;
}

const ControlInfo* find_control(const std::string& key) {
  for (const auto& control : known_controls()) {
    if (key == control.key) return &control;
  }
  return nullptr;
}

const ControlInfo* find_control(std::uint32_t id) {
  for (const auto& control : known_controls()) {
    if (id == control.id) return &control;
  }
  return nullptr;
}

std::int32_t device_value(const ControlInfo& control, int yaml_value) {
  if (control.id == V4L2_CID_EXPOSURE_AUTO) {
    return yaml_value != 0 ? V4L2_EXPOSURE_APERTURE_PRIORITY : V4L2_EXPOSURE_MANUAL;
  }
  return yaml_value;
}

}  // namespace naoloop::v4l2
