// The camera controls cameras.yaml may set, each with its V4L2 control id (V4L2_CID_*), in the
// order they are applied: the automatic modes first, so a manual value is set only once its
// automatic mode is off (UVC cameras ignore, or refuse, a manual exposure while auto exposure runs).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace naoloop::v4l2 {

struct ControlInfo {
  const char* key;   // in cameras.yaml
  std::uint32_t id;  // V4L2_CID_*
  int min;           // the range cameras.yaml accepts; the device's own range is checked on open
  int max;
  bool is_flag;               // true/false in YAML
  const char* automatic_key;  // the automatic mode that must be false for this value ("" if none)
  const char* unit;           // for messages
};

// Every control, in the order of application.
const std::vector<ControlInfo>& known_controls();
const ControlInfo* find_control(const std::string& key);
const ControlInfo* find_control(std::uint32_t id);

// One control's value as it goes to VIDIOC_S_CTRL (flags are 0/1; auto_exposure is mapped to the
// V4L2_CID_EXPOSURE_AUTO menu: true = V4L2_EXPOSURE_APERTURE_PRIORITY, the automatic mode UVC
// cameras offer, false = V4L2_EXPOSURE_MANUAL).
struct ControlValue {
  std::string key;
  std::uint32_t id = 0;
  std::int32_t value = 0;
};

std::int32_t device_value(const ControlInfo& control, int yaml_value);

}  // namespace naoloop::v4l2
