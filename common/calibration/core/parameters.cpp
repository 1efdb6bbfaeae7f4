#include "calibration/core/parameters.h"

namespace naoloop::calibration {

std::optional<int> param_from_name(std::string_view name) {
  for (int i = 0; i < kNumParams; ++i) {
    if (name == kParamNames[i]) return i;
  }
  return std::nullopt;
}

const char* param_description(int param) {
  switch (param) {
    case kHipYawPitch:
      return "shared HipYawPitch offset (one motor): LHipYawPitch and RHipYawPitch";
    case kRHipYawPitchDelta:
      return "RHipYawPitch minus LHipYawPitch (linkage twist)";
    case kTopCameraX:
      return "top camera roll about its optical axis";
    case kTopCameraY:
      return "top camera tilt";
    case kTopCameraZ:
      return "top camera pan";
    case kBottomCameraX:
      return "bottom camera roll about its optical axis";
    case kBottomCameraY:
      return "bottom camera tilt";
    case kBottomCameraZ:
      return "bottom camera pan";
    case kImuRoll:
      return "inertial unit roll offset (reading - true)";
    case kImuPitch:
      return "inertial unit pitch offset (reading - true)";
    default:
      return "joint offset (true = measured + offset)";
  }
}

bool is_leg_param(int param) { return param >= kHipYawPitch && param <= kRHipYawPitchDelta; }
bool is_camera_param(int param) { return param >= kTopCameraX && param <= kBottomCameraZ; }

std::string hip_yaw_pitch_model(const ParamMask& enabled) {
  std::string s =
      "one motor, one encoder: theta_LHipYawPitch = q + dq_HipYawPitch, theta_RHipYawPitch = q + "
      "dq_HipYawPitch";
  s += enabled[kRHipYawPitchDelta] ? " + dq_RHipYawPitchDelta (estimated)"
                                   : " (RHipYawPitchDelta off: no linkage twist)";
  return s;
}

}  // namespace naoloop::calibration
